// The two value-function bounds HSVI keeps (Smith & Simmons 2004, 2005):
//  - LowerBound: a set of alpha vectors, V_lo(b) = max_i b·α_i, initialised from the blind
//    policies (always doing one action). Each vector remembers the vectors its backup used at
//    the successor beliefs, and pruning keeps those too: then V_lo <= H V_lo holds for the set,
//    so acting by it earns at least V_lo (a witness-only prune broke this: RockSample[4,4]
//    after 500 backups claimed 17.92 and its policy earned 7.7);
//  - UpperBound: state ("corner") values from the fast informed bound (iterated down from the
//    cheaper MDP bound, updated in place) and a set of belief points, interpolated with the
//    sawtooth approximation
//      V_up(b) = c·b + min_i ratio_i(b) (v_i - c·b_i),  ratio_i(b) = min_{s∈b_i} b(s)/b_i(s).
// Both remember what they said at beliefs met before (a BeliefCache) and, asked again, try only
// the vectors or points added since: the same answer, computed from what changed. What a read
// remembers lives in a Reader. Several threads may read through one Reader at once with peek,
// which leaves it as it is; the caller then files their answers with remember, in an order of
// its choosing, so what the cache holds does not depend on which thread read what (the bound
// itself changes only while none reads it; see hsvi.cpp).
#pragma once
#include <array>
#include <cstdint>
#include <span>
#include <unordered_map>
#include <vector>

#include "core/pomdp/belief_cache.hpp"
#include "core/pomdp/policy.hpp"
#include "core/pomdp/pomdp.hpp"
#include "core/util/team.hpp"
#include "core/util/termination.hpp"

namespace aspectlab::pomdp {

class LowerBound {
  struct Best {
    std::uint32_t index = 0;
    std::uint32_t vectors = 0;  // how many there were: those after are still to try
    double value = 0;
  };

 public:
  // What one reader remembers of the beliefs it asked about.
  struct Reader {
    BeliefCache<Best> cache;
  };
  // An answer of peek, to be filed with remember.
  class Found {
   public:
    double value() const { return best_.value; }
    std::size_t index() const { return best_.index; }

   private:
    friend class LowerBound;
    std::uint64_t key_ = 0;
    Best best_;
  };
  // Iterates each blind policy to its fixed point, or until `stop` (cancel or deadline) trips.
  void init_blind(const Pomdp& m, const Termination& stop = {});
  // As Policy::value and Policy::best; a belief met before is tried only against newer vectors.
  double value(const SparseVector& b) const { return value(b, own_); }
  std::size_t best(const SparseVector& b) const { return best(b, own_); }
  double value(const SparseVector& b, Reader& r) const { return value(b, belief_hash(b), r); }
  std::size_t best(const SparseVector& b, Reader& r) const { return lookup(b, belief_hash(b), r).index; }
  // As value and best, leaving r as it is (safe while other threads peek through r too; at least
  // one vector must exist). remember(r, f) then files the answer in r, as the lookup would have.
  Found peek(const SparseVector& b, const Reader& r) const { return peek(b, belief_hash(b), r); }
  void remember(Reader& r, const Found& f) const;
  void remember(Reader& r, std::span<const Found> found) const;  // each in turn
  // Asks the memory for the slots remember(r, found) will write: a caller about to file several
  // batches asks for all of them first, so that their misses overlap.
  void prefetch(const Reader& r, std::span<const Found> found) const;
  // peek and value with b's belief_hash given: a caller that asks both bounds, or asks again,
  // hashes each belief once.
  Found peek(const SparseVector& b, std::uint64_t key, const Reader& r) const { return peek_part(b, key, r, 0, 1); }
  double value(const SparseVector& b, std::uint64_t key, Reader& r) const;
  // One of `parts` shares of peek's work (of the vectors still to try, the part-th share by
  // index), for several threads to split a long read; joined, the parts give peek's answer, in
  // any order.
  Found peek_part(const SparseVector& b, std::uint64_t key, const Reader& r, std::size_t part, std::size_t parts) const;
  static Found joined(const Found& x, const Found& y) {
    // The higher value; of equal ones the older vector, as a scan in order of index keeps.
    return y.best_.value > x.best_.value || (y.best_.value == x.best_.value && y.best_.index < x.best_.index) ? y : x;
  }
  // Bumped whenever vectors are dropped (their indices change): an index read before is stale.
  std::uint32_t epoch() const { return epoch_; }
  // Adds α (created at witness b by a backup that used the vectors `used` at b's successors)
  // unless it adds nothing there (b's value read through `reader`, the bound's own by default).
  bool add(AlphaVector alpha, int action, const SparseVector& witness, std::vector<std::uint32_t> used = {},
           Reader* reader = nullptr) {
    return add(std::move(alpha), action, witness, belief_hash(witness), std::move(used), reader);
  }
  // The same with the witness's belief_hash given.
  bool add(AlphaVector alpha, int action, const SparseVector& witness, std::uint64_t witness_key,
           std::vector<std::uint32_t> used, Reader* reader);
  // Drops vectors that are the best at none of the witnesses (plus `keep_at`) and that no kept
  // vector was built from.
  // The witnesses are read through `reader` (the bound's own by default), shared among `team`
  // when one is given.
  void prune(const SparseVector& keep_at, Reader* reader = nullptr, Team* team = nullptr);
  // Drops the oldest vectors until at most n remain, keeping the best at keep_at and whatever a
  // kept vector was built from (so possibly more than n). Only the memory budget asks for this.
  void drop_oldest(std::size_t n, const SparseVector& keep_at);
  std::size_t bytes() const;
  std::size_t size() const { return policy_.size(); }
  // false: prune by witnesses only (smaller, but acting by the set may earn less than it claims).
  void keep_what_vectors_were_built_from(bool on) { closed_ = on; }
  const AlphaVector& alpha(std::size_t i) const { return policy_.alpha[i]; }
  // At the end: no copy of every vector (and nothing cached refers to them any more).
  Policy take_policy() && {
    ++epoch_;
    return std::move(policy_);
  }

 private:
  Best lookup(const SparseVector& b, std::uint64_t key, Reader& r) const;

  // Marks (when closed_) every vector a marked one was built from.
  void mark_built_from(std::vector<char>& keep) const;
  // Keeps the vectors marked in `keep` and what they were built from; renumbers.
  void keep_closure(std::vector<char> keep);
  bool closed_ = true;

  Policy policy_;
  std::vector<SparseVector> witness_;
  // [i]: the vectors α_i's backup took at its successors (kept only when closed_)
  std::vector<std::vector<std::uint32_t>> used_;
  mutable Reader own_;
  std::uint32_t epoch_ = 1;  // bumped when vectors are dropped: the indices change
};

// Q(s,a) with the actions of a state side by side.
using QTable = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

// The MDP bound Q_MDP (the value if the state were seen), iterated down from R_max / (1-γ) to its
// fixed point or until `stop` trips: an upper bound on Q* at every iterate, and the start of
// FIB's iteration.
QTable mdp_upper_bound(const Pomdp& m, const Termination& stop = {});

class UpperBound {
  struct Known {
    double value;
    std::uint32_t log_position;
  };

 public:
  // What one reader remembers (values at beliefs met before, with where the change log stood
  // then) and its scratch (b as a dense vector during one evaluation).
  struct Reader {
    BeliefCache<Known> cache;
    std::vector<double> dense;
  };
  // A thread's scratch for peek: b as a dense vector during one evaluation.
  using Scratch = std::vector<double>;
  // An answer of peek, to be filed with remember.
  class Found {
   public:
    double value() const { return value_; }

   private:
    friend class UpperBound;
    std::uint64_t key_ = 0;
    double value_ = 0;
    std::uint32_t log_position_ = 0;
  };
  // FIB to its fixed point or until `stop` trips; with a deadline, the MDP bound gets a quarter of it.
  void init_fib(const Pomdp& m, const Termination& stop = {});
  double value(const SparseVector& b) const { return value(b, own_); }
  double value(const SparseVector& b, Reader& r) const;
  // As value, leaving r as it is (safe while other threads peek through r too, each with its
  // own scratch); remember(r, f) then files the answer in r.
  Found peek(const SparseVector& b, const Reader& r, Scratch& scratch) const {
    return peek(b, belief_hash(b), r, scratch);
  }
  void remember(Reader& r, const Found& f) const;
  void remember(Reader& r, std::span<const Found> found) const;        // each in turn; a default Found files nothing
  void prefetch(const Reader& r, std::span<const Found> found) const;  // as LowerBound's
  // peek and value with b's belief_hash given (as LowerBound's).
  Found peek(const SparseVector& b, std::uint64_t key, const Reader& r, Scratch& scratch) const;
  double value(const SparseVector& b, std::uint64_t key, Reader& r) const;
  // Readers on other threads never sort: a writer calls this before they read again.
  void sort_for_readers() const { sorted_order(); }
  void add(const SparseVector& b, double v) {
    add(b, belief_hash(b), v);
  }                                                              // keeps the smaller value at an existing point
  void add(const SparseVector& b, std::uint64_t key, double v);  // b's belief_hash given
  // Drops points the others already imply, in order; with a team of more than one, the members
  // first find which points all the others imply, the only ones that can go.
  void prune(Team* team = nullptr);
  std::size_t size() const { return points_.size(); }
  // beliefs (index, value, inverse), the index by state and the cache
  std::size_t bytes() const {
    const std::size_t inverse = dense_points() ? points_.size() * std::size_t(corner_.size()) : entries_;
    return entries_ * (2 * sizeof(int) + sizeof(double)) + inverse * sizeof(double) + own_.cache.bytes() +
           by_hash_.size() * 4 * sizeof(void*);
  }
  void freeze() { frozen_ = true; }  // no more points: the bound stays valid, it just stops tightening
  bool frozen() const { return frozen_; }
  const Eigen::VectorXd& corners() const { return corner_; }

 private:
  double value_excluding(const SparseVector& b, Scratch& dense, std::size_t skip,
                         const std::vector<char>* removed = nullptr) const;
  const std::vector<int>& sorted_order() const;
  // Bit s mod 256 for each state of a support: exact up to 256 states, a quick "not inside b"
  // beyond.
  using Signature = std::array<std::uint64_t, 4>;
  struct Point {
    SparseVector b;
    std::uint64_t key;  // belief_hash(b)
    double v;
    double excess;  // v - c·b (<= 0)
    // 1 / b(s): over the support, or, up to kDenseStates states, for every state (+inf outside
    // the support), so the ratio is one pass without a division or a branch.
    std::vector<double> inverse;
    Signature signature;
  };
  static constexpr int kDenseStates = 256;
  bool dense_points() const { return corner_.size() <= kDenseStates; }
  Point make_point(const SparseVector& b, std::uint64_t key, double v, double excess) const;
  static Signature signature(const SparseVector& b);
  // b into `dense` (1 elsewhere with dense points, 0 otherwise) for one evaluation, and out again.
  void load(const SparseVector& b, Scratch& dense) const;
  void unload(const SparseVector& b, Scratch& dense) const;
  // ratio(b) * excess for one point (0 when its support is not inside b's); b is in `dense`.
  double contribution(const Point& pt, std::size_t b_size, const Signature& b_signature, const Scratch& dense) const;
  void forget_changes();
  void reindex();
  void insert_in_order(int id);

  Eigen::VectorXd corner_;
  std::vector<Point> points_;
  // Points by state (the points on a corner), and by belief_hash (an equal point when one is
  // added; should two beliefs ever share a hash, the later is added as a point of its own).
  std::vector<std::vector<int>> by_state_;
  std::unordered_map<std::uint64_t, int> by_hash_;
  // The points by excess, most negative first: an evaluation stops at the first that cannot
  // lower the bound. Sorted again on the first evaluation after a change.
  mutable std::vector<int> order_;
  mutable bool order_dirty_ = true;
  mutable Reader own_;
  // The change log lists the points added or lowered since the last compaction of the points,
  // and -1 where a corner was lowered (corner_changed_at_ holds the position).
  std::vector<int> change_log_;
  std::vector<std::int64_t> corner_changed_at_;
  std::uint32_t epoch_ = 0;
  std::size_t entries_ = 0;
  bool frozen_ = false;
};

}  // namespace aspectlab::pomdp
