// A SEARCH action's model M = Pr(u_τ | p(φ_τ^σ) = 1) (Sec. 2.3.3.1): a 2-D histogram over the
// effector references (for the head: pan, tilt) where TRACK has converged before. It starts
// uniform (one pseudo-count per bin) and gains a count in the bin of every convergence; a
// reference is sampled as a bin by its mass, then uniformly within it, so the bin width is the
// kernel's bandwidth.
#pragma once
#include <array>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/util/rng.hpp"

namespace aspectlab::skills {

class SearchDistribution {
 public:
  SearchDistribution(std::array<double, 2> u_range, std::array<double, 2> v_range, int u_bins, int v_bins);

  std::array<double, 2> sample(Rng& rng) const;
  void add(std::array<double, 2> u);  // TRACK converged here
  double mass_within(std::array<double, 2> centre, double radius, bool learned_only) const;
  int presentations() const { return added_; }
  // How much of the distribution is still the uniform prior (one count per bin) rather than
  // learned: bins / (bins + presentations).
  double prior_share() const { return double(counts_.size()) / (double(counts_.size()) + added_); }
  double bin_width_u() const { return (u_[1] - u_[0]) / u_bins_; }
  double bin_width_v() const { return (v_[1] - v_[0]) / v_bins_; }
  nlohmann::json to_json() const;         // ranges, bins and the counts, row by row (v major)
  void restore(const nlohmann::json& j);  // counts and presentations of to_json(), for the same bins

 private:
  std::array<double, 2> centre_of(int i, int j) const;
  std::array<double, 2> u_, v_;
  int u_bins_, v_bins_;
  std::vector<double> counts_;  // [j * u_bins + i]
  int added_ = 0;
};

}  // namespace aspectlab::skills
