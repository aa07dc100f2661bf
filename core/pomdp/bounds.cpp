#include "core/pomdp/bounds.hpp"

#include <algorithm>
#include <chrono>
#include <limits>
#include <numeric>

namespace aspectlab::pomdp {
namespace {

double elapsed(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

void LowerBound::init_blind(const Pomdp& m, double budget) {
  const auto t0 = std::chrono::steady_clock::now();
  const double g = m.discount;
  policy_ = {};
  policy_.num_states = m.num_states;
  witness_.clear();
  for (int a = 0; a < m.num_actions; ++a) {
    // α_a = R(·,a) + γ T_a α_a, from the constant min_s R(s,a) / (1-γ) below it (each
    // iterate stays a lower bound on always doing a).
    Eigen::VectorXd alpha = Eigen::VectorXd::Constant(m.num_states, m.R.col(a).minCoeff() / (1.0 - g));
    const SparseMatrix& T = m.T[std::size_t(a)];
    Eigen::VectorXd next(m.num_states);
    for (int it = 0; it < 10000; ++it) {
      double change = 0;
      for (int s = 0; s < m.num_states; ++s) {
        double v = 0;
        for (int k = T.row_begin(s); k < T.row_end(s); ++k)
          v += T.value[std::size_t(k)] * alpha[T.index[std::size_t(k)]];
        next[s] = m.R(s, a) + g * v;
        change = std::max(change, std::abs(next[s] - alpha[s]));
      }
      alpha.swap(next);
      if (change < 1e-9 * (1.0 + alpha.cwiseAbs().maxCoeff()) || elapsed(t0) > budget) break;
    }
    policy_.alpha.push_back(to_alpha(alpha));
    policy_.action.push_back(a);
    witness_.push_back(SparseVector::from_dense(m.initial));
  }
}

bool LowerBound::add(const Eigen::VectorXd& computed, int action, const SparseVector& witness) {
  AlphaVector alpha = to_alpha(computed);
  if (!policy_.alpha.empty() && witness.dot(alpha) <= value(witness) + 1e-10) return false;
  policy_.alpha.push_back(std::move(alpha));
  policy_.action.push_back(action);
  witness_.push_back(witness);
  return true;
}

void LowerBound::prune(const SparseVector& keep_at) {
  std::vector<char> keep(policy_.size(), 0);
  keep[best(keep_at)] = 1;
  for (const SparseVector& w : witness_) keep[best(w)] = 1;
  Policy kept;
  kept.num_states = policy_.num_states;
  std::vector<SparseVector> kept_w;
  for (std::size_t i = 0; i < policy_.size(); ++i)
    if (keep[i]) {
      kept.alpha.push_back(std::move(policy_.alpha[i]));
      kept.action.push_back(policy_.action[i]);
      kept_w.push_back(std::move(witness_[i]));
    }
  policy_ = std::move(kept);
  witness_ = std::move(kept_w);
}

void LowerBound::drop_oldest(std::size_t n, const SparseVector& keep_at) {
  if (policy_.size() <= n) return;
  const std::size_t keep = best(keep_at);
  const std::size_t drop = policy_.size() - n;
  Policy kept;
  kept.num_states = policy_.num_states;
  std::vector<SparseVector> kept_w;
  std::size_t dropped = 0;
  for (std::size_t i = 0; i < policy_.size(); ++i) {
    if (dropped < drop && i != keep) {
      ++dropped;
      continue;
    }
    kept.alpha.push_back(std::move(policy_.alpha[i]));
    kept.action.push_back(policy_.action[i]);
    kept_w.push_back(std::move(witness_[i]));
  }
  policy_ = std::move(kept);
  witness_ = std::move(kept_w);
}

std::size_t LowerBound::bytes() const {
  std::size_t b = policy_.size() * std::size_t(policy_.num_states) * sizeof(float);
  for (const SparseVector& w : witness_) b += w.size() * (sizeof(int) + sizeof(double));
  return b;
}

void UpperBound::init_fib(const Pomdp& m, double budget) {
  const auto t0 = std::chrono::steady_clock::now();
  const int S = m.num_states, A = m.num_actions;
  const double g = m.discount;
  // Fast informed bound: Q(s,a) = R(s,a) + γ Σ_o max_a' Σ_s' T(s'|s,a) O(o|s',a) Q(s',a'),
  // iterated down from R_max / (1-γ); every iterate is an upper bound.
  const double rmax = m.R.maxCoeff();
  Eigen::MatrixXd Q = Eigen::MatrixXd::Constant(S, A, rmax / (1.0 - g));
  const auto terminal = m.terminal_states();
  for (int s = 0; s < S; ++s)
    if (terminal[std::size_t(s)]) Q.row(s).setZero();
  Eigen::MatrixXd next(S, A);
  std::vector<double> acc(std::size_t(m.num_observations) * std::size_t(A), 0.0);
  std::vector<int> seen;
  for (int it = 0; it < 100000; ++it) {
    double change = 0;
    for (int a = 0; a < A; ++a) {
      const SparseMatrix& T = m.T[std::size_t(a)];
      const SparseMatrix& Z = m.Z[std::size_t(a)];
      for (int s = 0; s < S; ++s) {
        seen.clear();
        for (int k = T.row_begin(s); k < T.row_end(s); ++k) {
          const int sp = T.index[std::size_t(k)];
          const double t = T.value[std::size_t(k)];
          for (int j = Z.row_begin(sp); j < Z.row_end(sp); ++j) {
            const int o = Z.index[std::size_t(j)];
            double* row = &acc[std::size_t(o) * std::size_t(A)];
            bool fresh = true;
            for (int x : seen) fresh = fresh && x != o;
            if (fresh) seen.push_back(o);
            const double w = t * Z.value[std::size_t(j)];
            for (int ap = 0; ap < A; ++ap) row[ap] += w * Q(sp, ap);
          }
        }
        double future = 0;
        for (int o : seen) {
          double* row = &acc[std::size_t(o) * std::size_t(A)];
          double best = -std::numeric_limits<double>::infinity();
          for (int ap = 0; ap < A; ++ap) {
            best = std::max(best, row[ap]);
            row[ap] = 0;
          }
          future += best;
        }
        next(s, a) = m.R(s, a) + g * future;
        change = std::max(change, std::abs(next(s, a) - Q(s, a)));
      }
    }
    Q.swap(next);
    if (change < 1e-9 * (1.0 + Q.cwiseAbs().maxCoeff()) || elapsed(t0) > budget) break;
  }
  corner_ = Q.rowwise().maxCoeff();
  points_.clear();
  dense_.assign(std::size_t(S), 0.0);
  by_state_.assign(std::size_t(S), {});
  order_dirty_ = true;
}

double UpperBound::value(const SparseVector& b) const { return value_excluding(b, points_.size()); }

double UpperBound::value_excluding(const SparseVector& b, std::size_t skip, const std::vector<char>* removed) const {
  const double cb = b.dot(corner_);
  if (points_.empty()) return cb;
  if (order_dirty_) {
    order_.resize(points_.size());
    std::iota(order_.begin(), order_.end(), 0);
    std::sort(order_.begin(), order_.end(),
              [&](int x, int y) { return points_[std::size_t(x)].excess < points_[std::size_t(y)].excess; });
    order_dirty_ = false;
  }
  for (std::size_t i = 0; i < b.size(); ++i) dense_[std::size_t(b.index[i])] = b.value[i];
  // Sawtooth: min over points whose support lies inside b's of ratio * excess, ratio the
  // smallest b(s) / b_i(s). The ratio is at most 1 (both sum to 1), so in order of excess the
  // first point that cannot beat the minimum ends the search; a point with a state b lacks
  // is left at its first such state.
  double best = 0;
  for (const int p : order_) {
    const std::size_t pi = std::size_t(p);
    const Point& pt = points_[pi];
    if (pt.excess >= best) break;
    if (pi == skip || (removed && (*removed)[pi])) continue;
    double ratio = std::numeric_limits<double>::infinity();
    bool inside = true;
    for (std::size_t k = 0; k < pt.b.size(); ++k) {
      const double v = dense_[std::size_t(pt.b.index[k])];
      if (v == 0.0) {
        inside = false;
        break;
      }
      ratio = std::min(ratio, v / pt.b.value[k]);
    }
    if (inside) best = std::min(best, ratio * pt.excess);
  }
  for (std::size_t i = 0; i < b.size(); ++i) dense_[std::size_t(b.index[i])] = 0.0;
  return cb + best;
}

void UpperBound::reindex() {
  for (auto& v : by_state_) v.clear();
  for (std::size_t p = 0; p < points_.size(); ++p)
    for (int s : points_[p].b.index) by_state_[std::size_t(s)].push_back(int(p));
  order_dirty_ = true;
}

void UpperBound::add(const SparseVector& b, double v) {
  const double excess = v - b.dot(corner_);
  if (excess >= 0 || b.size() == 0) return;  // the corners already say as much
  if (b.size() == 1) {
    // A corner: lower it. Every point on that state is then measured against the lower corner,
    // and those the corners now imply (excess >= 0) are dropped.
    const auto s = std::size_t(b.index[0]);
    corner_[Eigen::Index(s)] = v / b.value[0];
    bool dropped = false;
    for (int id : by_state_[s]) {
      Point& p = points_[std::size_t(id)];
      p.excess = p.v - p.b.dot(corner_);
      dropped |= p.excess >= 0;
    }
    order_dirty_ = true;
    if (dropped) {
      std::size_t kept = 0;
      entries_ = 0;
      for (std::size_t i = 0; i < points_.size(); ++i)
        if (points_[i].excess < 0) {
          entries_ += points_[i].b.size();
          if (kept != i) points_[kept] = std::move(points_[i]);  // a self-move would empty it
          ++kept;
        }
      points_.resize(kept);
      reindex();
    }
    return;
  }
  for (int id : by_state_[std::size_t(b.index[0])]) {  // an equal belief shares its first state
    Point& p = points_[std::size_t(id)];
    if (p.b == b) {
      if (v < p.v) {
        p.v = v;
        p.excess = excess;
        order_dirty_ = true;
      }
      return;
    }
  }
  if (frozen_) return;
  points_.push_back({b, v, excess});
  entries_ += b.size();
  const int id = int(points_.size()) - 1;
  for (int s : b.index) by_state_[std::size_t(s)].push_back(id);
  order_dirty_ = true;
}

void UpperBound::prune() {
  // Any subset of points is still an upper bound; drop those the remaining ones imply.
  std::vector<char> removed(points_.size(), 0);
  for (std::size_t i = 0; i < points_.size(); ++i)
    if (value_excluding(points_[i].b, i, &removed) <= points_[i].v + 1e-12) removed[i] = 1;
  std::vector<Point> kept;
  for (std::size_t i = 0; i < points_.size(); ++i)
    if (!removed[i]) kept.push_back(std::move(points_[i]));
  points_ = std::move(kept);
  entries_ = 0;
  for (const Point& p : points_) entries_ += p.b.size();
  reindex();
}

}  // namespace aspectlab::pomdp
