#include "core/pomdp/evaluate.hpp"

#include <cmath>
#include <random>

#include "core/pomdp/belief_cache.hpp"
#include "core/pomdp/belief_update.hpp"
#include "core/util/rng.hpp"

namespace aspectlab::pomdp {
namespace {

template <class Values>
int draw(Rng& rng, const std::vector<int>& index, const Values& weights) {
  std::discrete_distribution<std::size_t> d(weights.begin(), weights.end());
  return index[d(rng)];
}

}  // namespace

Evaluation evaluate_policy(const Pomdp& m, const Policy& p, int runs, std::uint64_t seed, int max_steps) {
  if (max_steps <= 0) {
    // Steps until γ^t · max|R| / (1-γ) < 1e-4 of max|R|.
    const double g = m.discount;
    max_steps = g < 1 ? int(std::ceil(std::log(1e-4 * (1 - g)) / std::log(g))) : 1000;
  }
  const auto terminal = m.terminal_states();
  BeliefUpdater up(m);
  const SparseVector b0 = SparseVector::from_dense(m.initial);
  double sum = 0, sum_sq = 0, steps = 0;
  // Runs share most of their beliefs (the same actions and observations give the same bits):
  // the policy's action at a belief met before is looked up, not recomputed over every vector.
  BeliefCache<int> actions;
  const auto action_at = [&](const SparseVector& b) {
    const std::uint64_t key = belief_hash(b);
    auto& slot = actions.slot(key);
    if (slot.key != key || slot.epoch != 1) slot = {key, 1, p.action_at(b)};
    return slot.entry;
  };
  for (int r = 0; r < runs; ++r) {
    Rng rng(derive_seed(seed, std::uint64_t(r)));
    int s = draw(rng, b0.index, b0.value);
    SparseVector b = b0;
    double total = 0, weight = 1;
    int t = 0;
    for (; t < max_steps && !terminal[std::size_t(s)]; ++t) {
      const int a = action_at(b);
      total += weight * m.R(s, a);
      weight *= m.discount;
      const SparseMatrix& T = m.T[std::size_t(a)];
      std::vector<int> idx(T.index.begin() + T.row_begin(s), T.index.begin() + T.row_end(s));
      std::vector<double> w(T.value.begin() + T.row_begin(s), T.value.begin() + T.row_end(s));
      s = draw(rng, idx, w);
      const SparseMatrix& Z = m.Z[std::size_t(a)];
      std::vector<int> oidx(Z.index.begin() + Z.row_begin(s), Z.index.begin() + Z.row_end(s));
      std::vector<double> ow(Z.value.begin() + Z.row_begin(s), Z.value.begin() + Z.row_end(s));
      const int o = draw(rng, oidx, ow);
      b = up.update(b, a, o).belief;
    }
    sum += total;
    sum_sq += total * total;
    steps += t;
  }
  Evaluation e;
  e.runs = runs;
  e.mean_reward = sum / runs;
  const double var = runs > 1 ? (sum_sq - sum * sum / runs) / (runs - 1) : 0.0;
  e.ci95 = 1.96 * std::sqrt(std::max(0.0, var) / runs);
  e.mean_steps = steps / runs;
  return e;
}

}  // namespace aspectlab::pomdp
