#include "app/pomdp_commands.hpp"

#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>

#include <sys/resource.h>

#include <nlohmann/json.hpp>

#include "core/pomdp/evaluate.hpp"
#include "core/pomdp/hsvi.hpp"
#include "core/pomdp/known_blocks.hpp"
#include "core/pomdp/pomdp_format.hpp"

namespace aspectlab::app {

using nlohmann::json;
using namespace aspectlab::pomdp;

namespace {

bool is_xml_path(const std::string& p) { return p.size() > 4 && (p.ends_with(".xml") || p.ends_with(".policy")); }

Policy read_policy(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::invalid_argument(path + ": cannot open the policy");
  std::ostringstream s;
  s << in.rdbuf();
  try {
    if (is_xml_path(path)) return Policy::from_appl_xml(s.str());
    return Policy::from_json(json::parse(s.str()));
  } catch (const json::exception& e) {
    throw std::invalid_argument(path + ": " + e.what());
  } catch (const std::invalid_argument& e) { throw std::invalid_argument(path + ": " + e.what()); }
}

}  // namespace

int run_solve(const SolveOptions& o) {
  const auto t_load = std::chrono::steady_clock::now();
  std::vector<std::string> notes;  // where a factored file's flat model differs from it
  Pomdp m = load_pomdp(o.file, &notes);
  const double load_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_load).count();
  std::FILE* table = o.json ? stderr : stdout;
  std::fprintf(table, "%s: %d states, %d actions, %d observations, discount %g (loaded in %.3f s)\n", o.file.c_str(),
               m.num_states, m.num_actions, m.num_observations, m.discount, load_s);
  for (const auto& n : notes) std::fprintf(table, "note: %s\n", n.c_str());
  if (o.block_size) {
    if (*o.block_size != 0 && m.num_states % *o.block_size != 0)
      throw std::invalid_argument("--block-size " + std::to_string(*o.block_size) + " does not divide the " +
                                  std::to_string(m.num_states) + " states");
    m.block_size = *o.block_size;
  }
  // A flat file declares no fully observed part: look for one (blocks of states whose block
  // stays known), offer it, and take it with --blocks.
  std::optional<int> found;
  if (m.block_size == 0) {
    found = known_block_size(m);
    if (found)
      std::fprintf(table,
                   "note: the states come in %d blocks of %d whose block stays known (mixed observability); "
                   "--blocks backs alpha vectors up over them\n",
                   m.num_states / *found, *found);
    if (found && o.blocks) m.block_size = *found;
  }
  const bool blocks = (o.blocks || o.block_size) && m.block_size > 0 && m.block_size < m.num_states;
  if ((o.blocks || o.block_size) && !blocks)
    std::fprintf(table, "blocks: none (no part of the state stays known; give --block-size)\n");
  if (blocks)
    std::fprintf(table, "blocks: %d of %d states (alpha vectors backed up over the blocks a belief touches)\n",
                 m.num_states / m.block_size, m.block_size);
  std::fprintf(table, "%10s %14s %14s %12s %8s %8s %8s\n", "time_s", "lower", "upper", "gap", "|alpha|", "|upper|",
               "trials");
  SolverOptions so;
  so.memory_mb = o.memory_mb;
  so.blocks = blocks;
  so.threads = o.threads;
  so.merged_observation_mass = o.merged_observation_mass;
  so.stop = Termination::seconds(o.timeout_s);
  if (o.backups) so.stop = so.stop.with_work(*o.backups);
  so.closed_policy = o.closed_policy;
  so.precision = o.precision;
  set_algorithm(so, o.algorithm);
  so.progress = [&](const SolverProgress& p) {
    std::fprintf(table, "%10.2f %14.6f %14.6f %12.6f %8zu %8zu %8ld\n", p.time_s, p.lower, p.upper, p.upper - p.lower,
                 p.alpha_vectors, p.upper_points, p.trials);
    std::fflush(table);
  };
  const SolveResult r = solve_hsvi(m, so);
  if (o.policy_out) {
    std::ofstream out(*o.policy_out, std::ios::binary | std::ios::trunc);
    if (!out) throw std::invalid_argument(*o.policy_out + ": cannot open for writing");
    out << (is_xml_path(*o.policy_out) ? r.policy.to_appl_xml() : r.policy.to_json().dump() + "\n");
  }
  json simulation = nullptr;
  if (o.simulate_runs > 0) {
    const Evaluation e = evaluate_policy(m, r.policy, o.simulate_runs, 1);
    simulation = {{"runs", e.runs}, {"mean_reward", e.mean_reward}, {"ci95", e.ci95}, {"mean_steps", e.mean_steps}};
    std::fprintf(table, "acting by the policy, %d runs: mean discounted reward %.4f ± %.4f (95%%)%s\n", e.runs,
                 e.mean_reward, e.ci95,
                 e.mean_reward + e.ci95 < r.final.lower || e.mean_reward - e.ci95 > r.final.upper
                     ? ": OUTSIDE the bounds"
                     : ", within the bounds");
  }
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  const double peak_mb = double(usage.ru_maxrss) / 1024.0;  // Linux: kilobytes
  const json result = {{"lower", r.final.lower},
                       {"upper", r.final.upper},
                       {"gap", r.final.upper - r.final.lower},
                       {"time_s", r.final.time_s},
                       {"status", to_string(r.status)},
                       {"algorithm", o.algorithm},
                       {"alpha_vectors", r.policy.size()},
                       {"upper_points", r.final.upper_points},
                       {"trials", r.final.trials},
                       {"backups", r.final.backups},
                       {"memory_mb", r.final.memory_mb},
                       {"states", m.num_states},
                       {"actions", m.num_actions},
                       {"observations", m.num_observations},
                       {"load_s", load_s},
                       {"peak_rss_mb", peak_mb},
                       {"block_size", m.block_size},
                       {"known_block_size", found ? json(*found) : json(nullptr)},
                       {"threads", o.threads},
                       {"merged_observation_mass", o.merged_observation_mass},
                       {"simulation", simulation}};
  if (o.json)
    std::cout << result.dump() << '\n';
  else
    std::printf("%s: [%.6f, %.6f] gap %.6f after %.2f s, %zu alpha vectors, peak memory %.0f MB\n",
                std::string(to_string(r.status)).c_str(), r.final.lower, r.final.upper, r.final.upper - r.final.lower,
                r.final.time_s, r.policy.size(), peak_mb);
  return 0;
}

int run_simulate(const SimulateOptions& o) {
  const Pomdp m = load_pomdp(o.file);
  const Policy p = read_policy(o.policy);
  if (p.num_states != m.num_states)
    throw std::invalid_argument(o.policy + ": the policy has " + std::to_string(p.num_states) + " states, the model " +
                                std::to_string(m.num_states));
  for (int a : p.action)
    if (a < 0 || a >= m.num_actions)
      throw std::invalid_argument(o.policy + ": action " + std::to_string(a) + " is not in the model");
  const Evaluation e = evaluate_policy(m, p, o.runs, o.seed);
  const json out = {{"runs", e.runs}, {"mean_reward", e.mean_reward}, {"ci95", e.ci95}, {"mean_steps", e.mean_steps}};
  if (o.json)
    std::cout << out.dump() << '\n';
  else
    std::printf("%d runs: mean discounted reward %.4f ± %.4f (95%%), %.1f steps on average\n", e.runs, e.mean_reward,
                e.ci95, e.mean_steps);
  return 0;
}

}  // namespace aspectlab::app
