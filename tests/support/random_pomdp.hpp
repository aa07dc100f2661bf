// Small random POMDPs for the solver's tests, and their exact finite-horizon values over the
// belief tree: what a valid pair of bounds must bracket.
#pragma once
#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "core/pomdp/belief_update.hpp"
#include "core/pomdp/pomdp.hpp"

namespace aspectlab::pomdp {

// A random POMDP small enough for exact finite-horizon values over the belief tree.
inline Pomdp random_pomdp(std::uint64_t seed, int S, int A, int O, double discount) {
  std::mt19937_64 rng(seed);
  std::gamma_distribution<double> gamma(0.5, 1.0);
  std::uniform_real_distribution<double> reward(-1.0, 1.0);
  auto row = [&](int n) {
    std::vector<double> w(static_cast<std::size_t>(n));
    double sum = 0;
    for (double& x : w) sum += x = gamma(rng) + 1e-3;
    for (double& x : w) x /= sum;
    return w;
  };
  auto matrix = [&](int rows, int cols) {
    SparseMatrix m;
    m.rows = rows;
    m.cols = cols;
    for (int r = 0; r < rows; ++r) {
      const auto w = row(cols);
      for (int c = 0; c < cols; ++c) {
        m.index.push_back(c);
        m.value.push_back(w[std::size_t(c)]);
      }
      m.start.push_back(int(m.index.size()));
    }
    return m;
  };
  Pomdp m;
  m.num_states = S;
  m.num_actions = A;
  m.num_observations = O;
  m.discount = discount;
  for (int a = 0; a < A; ++a) {
    m.T.push_back(matrix(S, S));
    m.Z.push_back(matrix(S, O));
  }
  m.R.resize(S, A);
  for (int s = 0; s < S; ++s)
    for (int a = 0; a < A; ++a) m.R(s, a) = reward(rng);
  const auto b = row(S);
  m.initial = Eigen::Map<const Eigen::VectorXd>(b.data(), S);
  return m;
}

// The optimal h-step value of b, by full expansion.
inline double exact_finite_horizon(const Pomdp& m, BeliefUpdater& up, const SparseVector& b, int h) {
  if (h == 0) return 0;
  double best = -1e300;
  for (int a = 0; a < m.num_actions; ++a) {
    double q = up.reward(b, a);
    for (const Successor& s : up.successors(b, a))
      q += m.discount * s.probability * exact_finite_horizon(m, up, s.belief, h - 1);
    best = std::max(best, q);
  }
  return best;
}

// What a valid pair of bounds on V*(b0) must bracket: the exact H-step value, plus what the
// remaining steps can add (hi) or take (lo).
struct ExactBracket {
  double value, lo, hi;
};
inline ExactBracket exact_bracket(const Pomdp& m, int H) {
  BeliefUpdater up(m);
  const double vh = exact_finite_horizon(m, up, SparseVector::from_dense(m.initial), H);
  const double tail = std::pow(m.discount, H) / (1 - m.discount);
  return {vh, vh + tail * m.R.minCoeff(), vh + tail * m.R.maxCoeff()};
}

}  // namespace aspectlab::pomdp
