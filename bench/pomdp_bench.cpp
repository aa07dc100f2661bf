// pomdp_bench FILE [--seconds 60] [--checkpoints 1,10,60] [--algorithm A] [--race T=L,...] [--threads N]: solves one
// .pomdp file and prints one Markdown table row: problem, |S|, |A|, |O|, load time, time to reach
// the gap 1e-3 (or "-"), the bounds at each checkpoint, the number of alpha vectors and the peak
// resident memory. One file per process, so the memory figure is that file's alone. With --race,
// one more column: for each lower bound L another solver reached in T seconds, when this one first
// reached it (L as printed stands for anything within half a unit of its last digit).
#include <sys/resource.h>

#include <cmath>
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
    std::fprintf(
        stderr,
        "usage: pomdp_bench FILE [--seconds S] [--checkpoints 1,10,60] [--algorithm hsvi2|hsvi2-gap|hsvi2-mixed]\n");
    return 2;
  }
  std::string file = argv[1];
  double seconds = 60;
  std::string algorithm = kDefaultAlgorithm;
  std::vector<double> checkpoints = {1, 10, 60};
  struct Race {
    std::string time, lower;  // as given, for the table
    double target = 0;        // the lower bound less half a unit of its last printed digit
    double reached_at = -1;
  };
  std::vector<Race> races;
  int threads = 1;
  for (int i = 2; i + 1 < argc; i += 2) {
    const std::string k = argv[i];
    if (k == "--seconds")
      seconds = std::atof(argv[i + 1]);
    else if (k == "--algorithm")
      algorithm = argv[i + 1];
    else if (k == "--threads")
      threads = std::atoi(argv[i + 1]);
    else if (k == "--race") {
      std::stringstream ss(argv[i + 1]);
      std::string t;
      while (std::getline(ss, t, ',')) {
        const auto eq = t.find('=');
        if (eq == std::string::npos) {
          std::fprintf(stderr, "--race: expected SECONDS=LOWER, got '%s'\n", t.c_str());
          return 2;
        }
        Race r{t.substr(0, eq), t.substr(eq + 1)};
        const auto dot = r.lower.find('.');
        const int decimals = dot == std::string::npos ? 0 : int(r.lower.size() - dot - 1);
        r.target = std::atof(r.lower.c_str()) - 0.5 * std::pow(10.0, -decimals);
        races.push_back(r);
      }
    } else if (k == "--checkpoints") {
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
    // A file the parser refuses is a row too: the table lists every shared file.
    std::string why = e.what();
    const std::string name = file.substr(file.find_last_of('/') + 1);
    if (why.rfind(file, 0) == 0) why = name + why.substr(file.size());  // FILE:LINE:COL without the directory
    for (char& c : why)
      if (c == '|' || c == '\n') c = ' ';
    std::printf("| %s | | | | | refused by the parser: %s |\n", name.c_str(), why.c_str());
    return 2;
  }
  std::vector<SolverProgress> at(checkpoints.size());
  std::vector<bool> filled(checkpoints.size(), false), initialised(checkpoints.size(), true);
  SolverProgress last{};
  bool reported = false;
  double converged_at = -1;
  SolverOptions o;
  o.stop = aspectlab::Termination::seconds(seconds);
  o.precision = 1e-3;
  set_algorithm(o, algorithm);
  o.threads = threads;
  o.progress_interval_s = 0;  // every trial: checkpoints and races are timed to the trial
  o.progress = [&](const SolverProgress& p) {
    for (Race& race : races)
      if (race.reached_at < 0 && p.lower >= race.target) race.reached_at = p.time_s;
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
    if (initialised[i])
      std::printf(" %.4f / %.4f |", at[i].lower, at[i].upper);
    else
      std::printf(" (initialising) |");
  }
  std::printf(" %zu | %.0f |", r.policy.size(), double(u.ru_maxrss) / 1024.0);
  if (!races.empty()) {
    std::string cell;
    for (const Race& race : races) {
      if (!cell.empty()) cell += "; ";
      char when[64];
      if (race.reached_at >= 0)
        std::snprintf(when, sizeof when, "%.3g s", race.reached_at);
      else
        std::snprintf(when, sizeof when, "not in %g s", seconds);
      cell += race.lower + " (" + race.time + " s): " + when;
    }
    std::printf(" %s |", cell.c_str());
  }
  std::printf("\n");
  return 0;
}
