// pomdp_bench FILE [--seconds 60] [--checkpoints 1,10,60] [--algorithm A]: solves one .pomdp file and
// prints one Markdown table row: problem, |S|, |A|, |O|, load time, time to reach the gap
// 1e-3 (or "-"), the bounds at each checkpoint, the number of alpha vectors and the peak
// resident memory. One file per process, so the memory figure is that file's alone.
#include <sys/resource.h>

#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

#include "core/pomdp/hsvi.hpp"
#include "core/pomdp/pomdp_format.hpp"

using namespace aspectlab::pomdp;

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: pomdp_bench FILE [--seconds S] [--checkpoints 1,10,60] [--algorithm hsvi2|hsvi2-gap|hsvi2-mixed]\n");
    return 2;
  }
  std::string file = argv[1];
  double seconds = 60;
  std::string algorithm = kDefaultAlgorithm;
  std::vector<double> checkpoints = {1, 10, 60};
  for (int i = 2; i + 1 < argc; i += 2) {
    const std::string k = argv[i];
    if (k == "--seconds") seconds = std::atof(argv[i + 1]);
    else if (k == "--algorithm") algorithm = argv[i + 1];
    else if (k == "--checkpoints") {
      checkpoints.clear();
      std::stringstream ss(argv[i + 1]);
      std::string t;
      while (std::getline(ss, t, ',')) checkpoints.push_back(std::atof(t.c_str()));
    }
  }
  Pomdp m;
  double load_s = 0;
  try {
    const auto t0 = std::chrono::steady_clock::now();
    m = load_pomdp(file);
    load_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  }
  std::vector<SolverProgress> at(checkpoints.size());
  std::vector<bool> filled(checkpoints.size(), false), initialised(checkpoints.size(), true);
  SolverProgress last{};
  bool reported = false;
  double converged_at = -1;
  SolverOptions o;
  o.timeout_s = seconds;
  o.precision = 1e-3;
  set_algorithm(o, algorithm);
  o.progress_interval_s = 0.05;
  o.progress = [&](const SolverProgress& p) {
    for (std::size_t i = 0; i < checkpoints.size(); ++i)
      if (!filled[i] && p.time_s > checkpoints[i]) {
        at[i] = last;  // the bounds as they stood at the checkpoint
        initialised[i] = reported;
        filled[i] = true;
      }
    last = p;
    reported = true;
    if (converged_at < 0 && p.upper - p.lower <= o.precision) converged_at = p.time_s;
  };
  SolveResult r;
  try {
    r = solve_hsvi(m, o);
  } catch (const std::exception& e) {
    std::printf("| %s | %d | %d | %d | %.2f | refused: %s |\n", file.substr(file.find_last_of('/') + 1).c_str(),
                m.num_states, m.num_actions, m.num_observations, load_s, e.what());
    return 0;
  }
  for (std::size_t i = 0; i < checkpoints.size(); ++i)
    if (!filled[i]) at[i] = r.final;  // converged (or stopped) before the checkpoint
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  std::printf("| %s | %d | %d | %d | %.2f | %s |", file.substr(file.find_last_of('/') + 1).c_str(), m.num_states,
              m.num_actions, m.num_observations, load_s,
              converged_at >= 0 ? (std::to_string(converged_at).substr(0, 6) + " s").c_str() : "-");
  for (std::size_t i = 0; i < at.size(); ++i) {
    if (initialised[i]) std::printf(" %.4f / %.4f |", at[i].lower, at[i].upper);
    else std::printf(" (initialising) |");
  }
  std::printf(" %zu | %.0f |\n", r.policy.size(), double(u.ru_maxrss) / 1024.0);
  return 0;
}
