// `aspectlab solve` and `aspectlab simulate`: the POMDP engine on .pomdp files.
#pragma once
#include <cstdint>
#include <optional>
#include <string>

namespace aspectlab::app {

struct SolveOptions {
  std::string file;
  double timeout_s = 60;                // a deadline, reported in the status when it cut the solve short
  std::optional<std::int64_t> backups;  // a work budget: the same policy on any machine
  bool closed_policy = false;           // acting by the policy earns its lower bound (core/pomdp/hsvi.hpp)
  double precision = 1e-3;
  std::string algorithm = "hsvi2-mixed";  // hsvi2 | hsvi2-gap | hsvi2-mixed | hsvi2-sampled
  std::optional<std::string> policy_out;  // .json, or APPL XML for .policy/.xml
  bool json = false;
  double memory_mb = 384;              // the bounds' memory budget (SolverOptions::memory_mb)
  bool blocks = false;                 // back vectors up over blocks (SolverOptions::blocks)
  std::optional<int> block_size;       // the blocks' size; default: the model's (POMDPX fullyObs)
  int simulate_runs = 0;               // then act by the policy this many times (seed 1) and report the mean
  int threads = 1;                     // threads sharing each node's work (SolverOptions::threads)
  double merged_observation_mass = 0;  // SolverOptions::merged_observation_mass
};
int run_solve(const SolveOptions& o);

struct SimulateOptions {
  std::string file;
  std::string policy;
  int runs = 1000;
  std::uint64_t seed = 1;
  bool json = false;
};
int run_simulate(const SimulateOptions& o);

}  // namespace aspectlab::app
