// Batch experiments run from the command line (`aspectlab experiment NAME`), with their
// results optionally stored in the same SQLite file the server reads.
#pragma once
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/plan/planner_registry.hpp"

namespace aspectlab::server {

const std::vector<NamedEntry>& experiment_names();

struct BoxRecognitionOptions {
  std::string planner = "mi";
  std::string filter = "bayes";
  int trials = 100;
  std::uint64_t seed = 1;
  int max_actions = 20;
  double threshold = 0.99;
  std::optional<std::string> db;     // store trials here
  std::optional<std::string> model;  // a model file instead of the scenario's
  std::string data_dir;
  bool json = false;
};

// Returns the process exit status; prints progress on stderr and the result on stdout.
int run_box_recognition(const BoxRecognitionOptions& o);

}  // namespace aspectlab::server
