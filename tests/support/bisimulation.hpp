// Whether two POMDPs over the same actions and observations are the same problem up to naming
// and merging states: the coarsest partition of both models' states into blocks that agree on
// R(s,a), on P(o|s,a) and on the probability of moving into each block (model minimization by
// partition refinement), and then the initial beliefs' mass per block. Bisimilar initial
// beliefs have the same value under every policy, so the solvers must agree on both.
#pragma once
#include <cmath>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include "core/pomdp/pomdp.hpp"

namespace aspectlab::testing {

inline std::string rounded(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.7f", std::abs(v) < 5e-8 ? 0.0 : v);
  return buf;
}

// The blocks' masses of b0 that differ (empty: the same problem), or a reason the models cannot be compared.
inline std::string bisimulation_difference(const pomdp::Pomdp& a, const pomdp::Pomdp& b) {
  if (a.num_actions != b.num_actions || a.num_observations != b.num_observations)
    return "different action or observation counts";
  const pomdp::Pomdp* model[2] = {&a, &b};
  const int n = a.num_states + b.num_states;
  auto which = [&](int u) { return u < a.num_states ? 0 : 1; };
  auto local = [&](int u) { return u < a.num_states ? u : u - a.num_states; };
  std::vector<int> block(std::size_t(n), 0);
  int blocks = 0;
  for (int round = 0;; ++round) {
    std::map<std::string, int> ids;
    std::vector<int> refined(static_cast<std::size_t>(n));
    for (int u = 0; u < n; ++u) {
      const pomdp::Pomdp& m = *model[which(u)];
      const int s = local(u);
      std::string key = round ? std::to_string(block[std::size_t(u)]) + "|" : "";
      for (int act = 0; act < m.num_actions; ++act) {
        key += rounded(m.R(s, act)) + ";";
        const auto& Z = m.Z[std::size_t(act)];
        for (int k = Z.row_begin(s); k < Z.row_end(s); ++k)
          if (Z.value[std::size_t(k)] > 5e-8)
            key += std::to_string(Z.index[std::size_t(k)]) + ":" + rounded(Z.value[std::size_t(k)]) + ",";
        if (round) {
          std::map<int, double> into;
          const auto& T = m.T[std::size_t(act)];
          const int offset = which(u) ? a.num_states : 0;
          for (int k = T.row_begin(s); k < T.row_end(s); ++k)
            into[block[std::size_t(T.index[std::size_t(k)] + offset)]] += T.value[std::size_t(k)];
          for (const auto& [blk, p] : into)
            if (p > 5e-8) key += "b" + std::to_string(blk) + ":" + rounded(p) + ",";
        }
        key += "/";
      }
      refined[std::size_t(u)] = ids.emplace(key, int(ids.size())).first->second;
    }
    const int count = int(ids.size());
    block.swap(refined);
    if (round > 0 && count == blocks) break;
    blocks = count;
  }
  std::vector<double> mass(std::size_t(blocks), 0.0);
  for (int s = 0; s < a.num_states; ++s) mass[std::size_t(block[std::size_t(s)])] += a.initial[s];
  for (int s = 0; s < b.num_states; ++s) mass[std::size_t(block[std::size_t(s + a.num_states)])] -= b.initial[s];
  std::string diff;
  for (int k = 0; k < blocks; ++k)
    if (std::abs(mass[std::size_t(k)]) > 1e-7)
      diff += "block " + std::to_string(k) + ": " + rounded(mass[std::size_t(k)]) + "; ";
  return diff;
}

}  // namespace aspectlab::testing
