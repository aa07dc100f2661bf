// The two value-function bounds HSVI keeps (Smith & Simmons 2004, 2005):
//  - LowerBound: a set of alpha vectors, V_lo(b) = max_i b·α_i, initialised from the blind
//    policies (always doing one action);
//  - UpperBound: state ("corner") values from the fast informed bound and a set of belief
//    points, interpolated with the sawtooth approximation
//      V_up(b) = c·b + min_i ratio_i(b) (v_i - c·b_i),  ratio_i(b) = min_{s∈b_i} b(s)/b_i(s).
#pragma once
#include <cstdint>
#include <vector>

#include "core/pomdp/policy.hpp"
#include "core/pomdp/pomdp.hpp"

namespace aspectlab::pomdp {

class LowerBound {
 public:
  void init_blind(const Pomdp& m, double seconds_budget);
  double value(const SparseVector& b) const { return policy_.value(b); }
  std::size_t best(const SparseVector& b) const { return policy_.best(b); }
  // Adds α (created at witness b) unless it adds nothing there.
  bool add(const Eigen::VectorXd& alpha, int action, const SparseVector& witness);
  // Drops vectors that are the best at none of the witnesses (plus `keep_at`).
  void prune(const SparseVector& keep_at);
  // Drops the vectors with the oldest witnesses (never the best at keep_at) until at most n remain.
  void drop_oldest(std::size_t n, const SparseVector& keep_at);
  std::size_t bytes() const;
  std::size_t size() const { return policy_.size(); }
  const AlphaVector& alpha(std::size_t i) const { return policy_.alpha[i]; }
  Policy take_policy() && { return std::move(policy_); }  // at the end: no copy of every vector

 private:
  Policy policy_;
  std::vector<SparseVector> witness_;
};

class UpperBound {
 public:
  void init_fib(const Pomdp& m, double seconds_budget);
  double value(const SparseVector& b) const;
  void add(const SparseVector& b, double v);  // keeps the smaller value at an existing point
  void prune();                               // drops points the others already imply
  std::size_t size() const { return points_.size(); }
  // beliefs (index, value, inverse) and the index by state
  std::size_t bytes() const {
    return entries_ * (2 * sizeof(int) + 2 * sizeof(double)) + cache_.size() * sizeof(CacheSlot);
  }
  void freeze() { frozen_ = true; }  // no more points: the bound stays valid, it just stops tightening
  bool frozen() const { return frozen_; }
  const Eigen::VectorXd& corners() const { return corner_; }

 private:
  double value_excluding(const SparseVector& b, std::size_t skip, const std::vector<char>* removed = nullptr) const;
  struct Point {
    SparseVector b;
    double v;
    double excess;                // v - c·b (<= 0)
    std::vector<double> inverse;  // 1 / b(s) over b's support: the ratio without a division
    std::uint64_t signature;      // bit s mod 64 for each s in the support: a quick "not inside b"
  };
  static Point make_point(const SparseVector& b, double v, double excess);
  static std::uint64_t signature(const SparseVector& b);
  static std::uint64_t hash(const SparseVector& b);
  // ratio(b) * excess for one point (0 when its support is not inside b's); b is in dense_.
  double contribution(const Point& pt, std::size_t b_size, std::uint64_t outside_b) const;
  void forget_changes();
  void reindex();

  Eigen::VectorXd corner_;
  std::vector<Point> points_;
  // Points by state, to find an equal point when one is added and the points on a corner.
  std::vector<std::vector<int>> by_state_;
  // The points by excess, most negative first: an evaluation stops at the first that cannot
  // lower the bound. Sorted again on the first evaluation after a change.
  mutable std::vector<int> order_;
  mutable bool order_dirty_ = true;
  mutable std::vector<double> dense_;  // scratch: b as a dense vector during one evaluation
  // Values at beliefs met before (HSVI's trials from b0 meet most beliefs many times), kept in
  // a direct-mapped table by a 64-bit hash of the belief, with where the change log stood then.
  // The change log lists the points added or lowered since the last compaction of the points,
  // and -1 where a corner was lowered (corner_changed_at_ holds the position).
  struct CacheSlot {
    std::uint64_t key = 0;
    double value = 0;
    std::uint32_t log_position = 0, epoch = 0;
  };
  static constexpr std::size_t kCacheSlots = std::size_t{1} << 18;
  mutable std::vector<CacheSlot> cache_;
  std::vector<int> change_log_;
  std::vector<std::int64_t> corner_changed_at_;
  std::uint32_t epoch_ = 0;
  std::size_t entries_ = 0;
  bool frozen_ = false;
};

}  // namespace aspectlab::pomdp
