// Runs the aspectlab binary as a user does: its exit status, stdout and stderr.
#pragma once
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

namespace {

struct CliRun {
  int status;
  std::string out;  // stdout only
  std::string err;
};

CliRun run(const std::string& args) {
  const auto err_file = std::filesystem::temp_directory_path() / ("aspectlab-cli-err-" + std::to_string(getpid()));
  const std::string cmd = std::string(ASPECTLAB_BINARY) + " " + args + " 2>" + err_file.string();
  CliRun r{};
  FILE* p = popen(cmd.c_str(), "r");
  char buf[4096];
  std::size_t n;
  while ((n = fread(buf, 1, sizeof buf, p)) > 0) r.out.append(buf, n);
  const int st = pclose(p);
  r.status = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  std::ifstream e(err_file);
  r.err.assign(std::istreambuf_iterator<char>(e), {});
  std::filesystem::remove(err_file);
  return r;
}

}  // namespace
