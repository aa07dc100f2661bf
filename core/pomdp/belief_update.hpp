// Belief arithmetic on a sparse POMDP: the prediction b^a(s') = Σ_s T(s'|s,a) b(s) and its
// split by observation, P(o|b,a) and b^{a,o}(s') ∝ O(o|s',a) b^a(s') — the Bayes filter of
// Sec. 4.1 in the POMDP's terms, used by the solver, the evaluator and the planner.
#pragma once
#include <vector>

#include "core/pomdp/pomdp.hpp"

namespace aspectlab::pomdp {

struct Successor {
  // The observations that successors() merged into one (see there) are listed as this one.
  static constexpr int kMerged = -1;
  int observation = 0;
  double probability = 0;  // P(o | b, a); for kMerged, the sum over the merged observations
  SparseVector belief;     // b^{a,o}, normalised; for kMerged, Σ_o P(o|b,a) b^{a,o} normalised
  bool merged() const { return observation == kMerged; }
};

class BeliefUpdater {
 public:
  explicit BeliefUpdater(const Pomdp& m)
      : m_(m), scratch_(std::size_t(m.num_states), 0.0), mark_(std::size_t(m.num_states), 0) {}

  SparseVector predict(const SparseVector& b, int a);
  // Every observation with P(o|b,a) > 0, in increasing order of o.
  std::vector<Successor> successors(const SparseVector& b, int a);
  // The same into `out` (its beliefs recycled first), the beliefs taken from `spare` while it
  // has any: a caller that hands finished beliefs back to `spare` allocates almost nothing.
  // With `merged_mass` > 0, the least likely observations, together at most that share of
  // P(·|b,a), come last as one Successor::kMerged (when there are two or more of them): their
  // mixture, which a solver can bound without a belief per observation (see hsvi.hpp).
  void successors(const SparseVector& b, int a, std::vector<Successor>& out, std::vector<SparseVector>& spare,
                  double merged_mass = 0.0);
  // One successor (the filter step); probability 0 and an empty belief if o is impossible.
  Successor update(const SparseVector& b, int a, int o);
  double reward(const SparseVector& b, int a) const {
    double r = 0;
    for (std::size_t i = 0; i < b.size(); ++i) r += b.value[i] * m_.R(b.index[i], a);
    return r;
  }

 private:
  void predict_into(const SparseVector& b, int a, SparseVector& out);

  const Pomdp& m_;
  std::vector<double> scratch_;
  std::vector<char> mark_;
  std::vector<int> touched_;
  // successors()' scratch: b^a, and per observation its states, P(o|b,a) and place in the answer
  SparseVector predicted_;
  std::vector<int> count_, slot_, seen_, by_mass_;
  std::vector<double> mass_;
};

}  // namespace aspectlab::pomdp
