#include "core/pomdp/hsvi.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <deque>
#include <limits>
#include <memory>
#include <optional>
#include <random>
#include <stdexcept>

#include "core/pomdp/belief_cache.hpp"
#include "core/pomdp/belief_update.hpp"
#include "core/util/team.hpp"

namespace aspectlab::pomdp {

std::string_view to_string(SolveStatus s) {
  switch (s) {
    case SolveStatus::Converged:
      return "converged";
    case SolveStatus::BudgetSpent:
      return "budget_spent";
    case SolveStatus::Deadline:
      return "deadline";
    case SolveStatus::Cancelled:
      return "cancelled";
  }
  return "?";
}

void set_algorithm(SolverOptions& o, std::string_view name) {
  if (name == "hsvi2") {
    o.gap_fraction = 0.0;
    o.alternate_trials = false;
    o.corner_sweeps = false;
    o.sample_observations = false;
  } else if (name == "hsvi2-gap") {
    o.gap_fraction = 0.5;
    o.alternate_trials = false;
    o.corner_sweeps = true;
    o.sample_observations = false;
  } else if (name == "hsvi2-mixed" || name == "hsvi2-sampled") {
    o.gap_fraction = 0.5;
    o.alternate_trials = true;
    o.corner_sweeps = true;
    o.sample_observations = name == "hsvi2-sampled";
  } else {
    throw std::invalid_argument("unknown algorithm '" + std::string(name) +
                                "' (known: hsvi2, hsvi2-gap, hsvi2-mixed, hsvi2-sampled)");
  }
}

namespace {

using Clock = std::chrono::steady_clock;

// Worker::expansions: the bits of its count (the solver takes fewer than 2^24 actions).
constexpr int kExpansionBits = 24;

// What one member of the solver's team owns: its belief arithmetic and the scratch of its reads
// of the upper bound and of its share of a backup. Only its member writes it during a job (so it
// starts on a cache line of its own), and what belongs to one job is marked with that job's
// number rather than reset by the calling thread.
struct alignas(64) Worker {
  explicit Worker(const Pomdp& m) : up(m), g(std::size_t(m.num_states)), g_stamp(std::size_t(m.num_states), 0) {}
  BeliefUpdater up;
  UpperBound::Scratch hi;
  std::vector<double> g;               // g(s') of the vector under way
  std::vector<std::uint32_t> g_stamp;  // g[s'] is of the vector whose stamp this is
  std::vector<SparseVector> spare;     // beliefs done with, to fill again (no allocation)
  std::vector<std::size_t> expanded;   // the actions it expanded in the job expansions names
  // job << kExpansionBits | expanded.size(): the job `expanded` is of, and its count for the
  // others to watch (only this member writes it)
  alignas(64) std::atomic<std::uint64_t> expansions{0};
  std::uint64_t expanded_job() const { return expansions.load(std::memory_order_relaxed) >> kExpansionBits; }
};

// With several threads (SolverOptions::threads) the trials stay one sequence, and the work at
// each belief node is shared: the members take the actions to expand and, in the same job, the
// successors whose bounds to read (expand_and_read), then the grains of the backed-up vector's
// states (Team::for_each: each its home range first, so what a member reads stays in its core's
// caches from node to node). No bound changes while a job reads it, so nothing is locked: the
// bounds change on the calling thread between jobs, except the backup's upper-bound point and
// filing, which go to the vector's job (it reads neither). The bounds are read through one
// reader per bound (what they said at beliefs met before): during a job the members only peek
// through it, and what they found is filed afterwards, in the order of the successors. So what
// the readers hold, and the solve, do not depend on which member read what, nor on the number of
// threads.
class Hsvi {
 public:
  Hsvi(const Pomdp& m, const SolverOptions& o) : m_(m), opt_(o), team_(std::max(1, o.threads)), t0_(Clock::now()) {
    b0_ = SparseVector::from_dense(m.initial);
    b0_key_ = belief_hash(b0_);
    lo_.keep_what_vectors_were_built_from(o.closed_policy);
    // With a deadline, initialisation gets a fifth of it, half for each bound; either way it
    // stops at once on cancel.
    const auto& span = o.stop.deadline_span_s();
    const auto phase = [&](double share) {
      return span ? o.stop.without_work().with_deadline(std::max(0.025, share * *span)) : o.stop.without_work();
    };
    // The two bounds start from nothing of each other's: with a team, side by side.
    const Termination lo_phase = phase(0.1), hi_phase = phase(0.1);
    team_.for_each(2, 1, [&](int, std::size_t which) {
      if (which == 0)
        lo_.init_blind(m, lo_phase);
      else
        hi_.init_fib(m, hi_phase);
    });
    lo_pruned_ = lo_.size();
    for (int k = 0; k < team_.size(); ++k) workers_.push_back(std::make_unique<Worker>(m));
    record();
  }

  SolveResult run() {
    trials();
    SolveResult r;
    r.status = status_;
    record();
    report(true);
    r.final = p_;
    r.policy = std::move(lo_).take_policy();
    return r;
  }

 private:
  // Trials until the gap closes or the termination condition says stop.
  void trials() {
    for (;;) {
      if (gap() <= opt_.precision) {
        status_ = SolveStatus::Converged;
        return;
      }
      if (const StopCause c = opt_.stop.check(backups_); c != StopCause::None) {
        status_ = c == StopCause::Cancelled  ? SolveStatus::Cancelled
                  : c == StopCause::Deadline ? SolveStatus::Deadline
                                             : SolveStatus::BudgetSpent;
        return;
      }
      // The trial's target: the final precision, or a fraction of the gap still open at b0 when
      // that is larger, so early trials stay shallow and the bounds tighten sooner. With
      // alternate_trials, plain trials (aiming at the final precision, so deep rewards as in
      // Tag are still found) and gap trials (shallow, tightening the bounds sooner) share the
      // work equally, counted in backups: the next trial is of the kind that has had fewer.
      const bool plain = opt_.alternate_trials && plain_backups_ < gap_backups_;
      trial_epsilon_ = plain ? opt_.precision : std::max(opt_.precision, opt_.gap_fraction * gap());
      const long trial_start = backups_;
      explore(b0_, b0_key_, 0);
      keep_levels_within_memory();
      (plain ? plain_backups_ : gap_backups_) += backups_ - trial_start;
      if (opt_.corner_sweeps && double(corner_backups_) <= kCornerShare * double(backups_)) {
        const long sweep_start = backups_;
        sweep_corners();
        corner_backups_ += backups_ - sweep_start;
      }
      ++p_.trials;
      record();
      if (lo_.size() > 2 * lo_pruned_) {
        lo_.prune(b0_, &lo_reader_, &team_);
        lo_pruned_ = std::max<std::size_t>(lo_.size(), 16);
      }
      if (hi_.size() > 2 * hi_pruned_) {
        hi_.prune(&team_);
        hi_pruned_ = std::max<std::size_t>(hi_.size(), 16);
      }
      keep_within_memory();
      bounds_changed();
      report(false);
    }
  }

  double elapsed() const { return std::chrono::duration<double>(Clock::now() - t0_).count(); }
  bool stop_requested() const { return opt_.stop.should_stop(backups_); }
  double gap() const { return p_.upper - p_.lower; }
  int members() const { return team_.size(); }
  // The shares expand_and_read splits a lower-bound read into: with a team and beliefs that
  // can be long, two, so that the members' last reads in a job are short. One alone gains
  // nothing by it, and on a small model (Tiger-grid's 36 states, Hallway2's 92) a read is so
  // short that the extra claims and look-ups cost more than they even out.
  std::size_t lower_parts() const { return split_lower_reads_ ? 2 : 1; }
  // The upper bound sorts its points on the first read after a change: with a team, sort now,
  // before several members read it at once.
  void bounds_changed() {
    if (members() > 1) hi_.sort_for_readers();
  }

  void keep_within_memory() {
    const double mb = 1024.0 * 1024.0;
    if (!hi_.frozen() && double(hi_.bytes()) > opt_.memory_mb * mb / 3) {
      hi_.prune(&team_);
      if (double(hi_.bytes()) > opt_.memory_mb * mb / 3) hi_.freeze();
    }
    if (double(lo_.bytes()) > opt_.memory_mb * mb * 2 / 3) {
      lo_.prune(b0_, &lo_reader_, &team_);
      const double per_vector = double(lo_.bytes()) / double(std::max<std::size_t>(1, lo_.size()));
      const auto allowed = std::size_t(0.8 * opt_.memory_mb * mb * 2 / 3 / per_vector);
      lo_.drop_oldest(std::max<std::size_t>(allowed, 1), b0_);
    }
  }

  // The bounds at b0 only ever tighten: keep the best of what each has shown.
  void record() {
    p_.lower = std::max(p_.lower, lo_.value(b0_));
    p_.upper = std::min(p_.upper, hi_.value(b0_));
    p_.alpha_vectors = lo_.size();
    p_.upper_points = hi_.size();
    p_.memory_mb = double(lo_.bytes() + hi_.bytes()) / (1024.0 * 1024.0);
    p_.backups = backups_;
    p_.time_s = elapsed();
  }
  void report(bool last) {
    if (!opt_.progress) return;
    if (!last && p_.time_s - last_report_ < opt_.progress_interval_s) return;
    last_report_ = p_.time_s;
    opt_.progress(p_);
  }

  // What a node holds for one action, on cache lines of its own: the member expanding the action
  // writes them while the others expand theirs.
  struct alignas(64) NodeAction {
    std::vector<Successor> next;
    std::vector<double> upper;       // [k]: V_up at next[k], as last computed
    std::vector<std::uint64_t> key;  // [k]: belief_hash of next[k]
    double reward = 0;               // R(b,a)
    int expanded_by = 0;             // the member that computed next
  };
  struct Node {
    std::vector<NodeAction> action;  // [a]
    bool rewards_known = false;
  };

  // The node of a trial's level `depth`, emptied of what an earlier trial left there but not of
  // its vectors' room: a trial allocates nothing for its nodes once the levels exist.
  Node& node_at(int depth) {
    while (nodes_.size() <= std::size_t(depth)) nodes_.emplace_back();
    levels_in_trial_ = std::max(levels_in_trial_, std::size_t(depth) + 1);
    return for_new_belief(nodes_[std::size_t(depth)]);
  }
  static Node& for_new_belief(Node& n) {
    n.rewards_known = false;  // so that expand computes the rewards of this node's belief
    return n;
  }

  // A node keeps its beliefs until its level is next expanded: the member that expands an
  // action there takes that action's old beliefs into its spares (BeliefUpdater::successors) and
  // fills them again, all on its own thread, so neither the beliefs nor its spares are written
  // by another core between its uses. A member keeps what the deepest trial's levels have held
  // at once, plus a node's worth (spare_cap); whatever is beyond is freed.
  std::size_t spare_cap() const { return spare_cap_ + kept_beliefs_peak_; }
  // Only for levels whose beliefs must not stay in the node (past kept_successors_mb): to the
  // spares of the member that computed them.
  void recycle(SparseVector&& belief, int member) {
    std::vector<SparseVector>& spare = workers_[std::size_t(member)]->spare;
    if (spare.size() < spare_cap()) spare.push_back(std::move(belief));
  }
  // After a trial: should the levels hold more than kept_successors_mb between them (their
  // beliefs from different trials), the deepest give theirs back until they are within it.
  void keep_levels_within_memory() {
    levels_holding_ = std::max(levels_holding_, levels_in_trial_);
    levels_in_trial_ = 0;
    std::size_t held = 0;
    for (std::size_t d = 0; d < levels_holding_; ++d) held += successors_held(nodes_[d]).second;
    while (held > kept_entries_cap_ && levels_holding_ > 0) {
      Node& deepest = nodes_[--levels_holding_];
      held -= successors_held(deepest).second;
      recycle(deepest);
    }
  }
  void recycle(Node& n) {
    for (NodeAction& na : n.action) {
      for (Successor& x : na.next) recycle(std::move(x.belief), na.expanded_by);
      na.next.clear();
    }
  }

  // What the bounds are asked at a node's successors: the upper bound at the successors of
  // action `upper_of` (of every action when -1) into Node::upper, with `lower` the lower bound
  // at every successor, and at `lower_also_at` when given (the node's own belief, which the
  // backup asks about). Reading the lower bound at every action's successors on the way down
  // costs next to nothing more: the backup on the way up reads them all again, and then tries
  // only the vectors added since.
  struct Reads {
    int upper_of = -1;
    bool lower = true;
    const SparseVector* lower_also_at = nullptr;
    std::uint64_t lower_also_key = 0;
    // Room for the dense vector a backup may build, sized by a member out of actions unless it
    // is already: the allocation then overlaps the others' reads instead of waiting for them.
    AlphaVector::Values* vector_room = nullptr;
    bool upper_at(std::size_t a) const { return upper_of < 0 || a == std::size_t(upper_of); }
  };

  // Where one action stands in expand_and_read's job (its successors computed in job
  // `expanded`, the next of them to read) and what the reads found there, on lines of its own.
  struct alignas(64) ActionReads {
    std::atomic<std::uint64_t> expanded{0};
    std::atomic<std::uint32_t> next{0};
    std::vector<UpperBound::Found> upper_found;  // [k]
    // [k]: the first part's answer, joined with the others' (other_parts) after the job
    std::vector<LowerBound::Found> lower_found;
    std::vector<LowerBound::Found> other_parts;  // [k * (lower_parts() - 1) + part - 1]
  };

  // The successors of every action (unless `successors_kept`: the node has them from its last
  // expansion) and its rewards (unless it has them), then `reads` at them, in one team job: the
  // members expand their home ranges of the actions, each taken whole (a member out of its own
  // takes what is left of another's), and a member out of actions reads at the successors of
  // those it expanded (in its cache still), then at any the other members have expanded, one
  // successor at a time. Actions differ in work (RockSample's checks have two successors to a
  // move's one), but the reads even that out; taking the actions one at a time instead cost more
  // in hand-offs, and moved an action's beliefs, kept for its next expansion, between cores.
  // The answers are filed afterwards in the order of the actions and their successors.
  // `file`: file the answers before returning; else the caller files them (file_upper,
  // file_lower) before it next reads that bound.
  void expand_and_read(const SparseVector& b, Node& n, bool successors_kept, const Reads& reads, bool file = true) {
    const std::size_t A = std::size_t(m_.num_actions);
    const bool rewards = !n.rewards_known;
    n.rewards_known = true;
    n.action.resize(A);
    // Nothing of the last job is reset here: what the members read is marked with this job's
    // number, so the lines they write stay in their own cores' caches.
    const std::uint64_t job = ++jobs_;
    const auto expand = [&](int t, std::size_t a) {
      Worker& w = *workers_[std::size_t(t)];
      NodeAction& na = n.action[a];
      ActionReads& r = action_reads_[a];
      if (!successors_kept) {
        w.up.successors(b, int(a), na.next, w.spare, opt_.merged_observation_mass);
        if (w.spare.size() > spare_cap()) w.spare.resize(spare_cap());
        na.key.resize(na.next.size());
        for (std::size_t k = 0; k < na.next.size(); ++k) na.key[k] = belief_hash(na.next[k].belief);
      }
      const std::size_t count = na.next.size();
      // The readers' slots its reads will look up, asked for now: the calling thread filed them,
      // so with a team their lines are on another core, and they come over during the rest.
      for (std::size_t k = 0; k < count; ++k) {
        if (reads.upper_at(a)) hi_reader_.cache.prefetch(na.key[k], /*to_write=*/false);
        if (reads.lower) lo_reader_.cache.prefetch(na.key[k], /*to_write=*/false);
      }
      if (rewards) na.reward = w.up.reward(b, int(a));
      if (reads.upper_at(a)) {
        na.upper.resize(count);
        r.upper_found.assign(count, {});  // what is not read files nothing
      }
      if (reads.lower) {
        r.lower_found.resize(count);
        r.other_parts.resize(count * (lower_parts() - 1));
      }
      if (!successors_kept) na.expanded_by = t;
      if (w.expanded_job() != job) w.expanded.clear();
      w.expanded.push_back(a);
      r.next.store(0, std::memory_order_relaxed);
      r.expanded.store(job, std::memory_order_release);
      w.expansions.store(job << kExpansionBits | w.expanded.size(), std::memory_order_release);
    };
    // A successor's reads are items of their own, so that the members' last ones in a job are
    // short: the upper bound (when asked) and the lower_parts() shares of the lower bound's.
    const auto items_per_successor = [&](std::size_t a) {
      return std::size_t(reads.upper_at(a) ? 1 : 0) + (reads.lower ? lower_parts() : 0);
    };
    const auto read = [&](Worker& w, std::size_t a, std::size_t item) {
      NodeAction& na = n.action[a];
      ActionReads& r = action_reads_[a];
      const std::size_t per = items_per_successor(a), k = item / per;
      const Successor& x = na.next[k];
      const std::uint64_t key = na.key[k];
      if (const std::size_t role = item % per; !reads.upper_at(a) || role > 0) {
        const std::size_t part = reads.upper_at(a) ? role - 1 : role;
        const LowerBound::Found f = lo_.peek_part(x.belief, key, lo_reader_, part, lower_parts());
        (part == 0 ? r.lower_found[k] : r.other_parts[k * (lower_parts() - 1) + part - 1]) = f;
      } else {
        if (x.merged()) {  // a bound on V* at each merged belief, linear, so on their mixture: the corners'
          na.upper[k] = x.belief.dot(hi_.corners());
        } else {
          r.upper_found[k] = hi_.peek(x.belief, key, hi_reader_, w.hi);
          na.upper[k] = r.upper_found[k].value();
        }
      }
    };
    // The items of expanded action a not yet taken, one at a time.
    const auto read_action = [&](Worker& w, std::size_t a) {
      ActionReads& r = action_reads_[a];
      const std::size_t count = n.action[a].next.size() * items_per_successor(a);
      if (r.next.load(std::memory_order_relaxed) >= count) return;
      for (std::size_t k; (k = r.next.fetch_add(1, std::memory_order_relaxed)) < count;) read(w, a, k);
    };
    // How many actions the members have expanded in this job so far.
    const auto expanded_so_far = [&] {
      std::size_t total = 0;
      for (const auto& w : workers_) {
        const std::uint64_t e = w->expansions.load(std::memory_order_acquire);
        if (e >> kExpansionBits == job) total += e & ((std::uint64_t{1} << kExpansionBits) - 1);
      }
      return total;
    };
    const std::size_t home_range = (A + std::size_t(members()) - 1) / std::size_t(members());
    team_.for_each(A, home_range, expand, [&](int t) {
      Worker& w = *workers_[std::size_t(t)];
      if ((reads.lower_also_at || reads.vector_room) &&
          own_belief_job_.exchange(job, std::memory_order_relaxed) != job) {
        if (reads.lower_also_at) at_b_ = lo_.peek(*reads.lower_also_at, reads.lower_also_key, lo_reader_);
        if (reads.vector_room && reads.vector_room->size() != std::size_t(m_.num_states))
          *reads.vector_room = AlphaVector::Values(std::size_t(m_.num_states));
      }
      if (w.expanded_job() == job)
        for (const std::size_t a : w.expanded) read_action(w, a);
      // Then what is left of the others' actions. A member waiting for an expansion to finish
      // watches the members' counts, not the actions' lines, which their owners are still writing.
      for (;;) {
        const std::size_t seen = expanded_so_far();
        for (std::size_t a = 0; a < A; ++a)
          if (action_reads_[a].expanded.load(std::memory_order_acquire) == job) read_action(w, a);
        if (seen == A) break;
        while (expanded_so_far() == seen) Team::relax();
      }
    });
    if (reads.lower && lower_parts() > 1)
      for (std::size_t a = 0; a < A; ++a) {
        ActionReads& r = action_reads_[a];
        for (std::size_t k = 0; k < r.lower_found.size(); ++k)
          for (std::size_t p = 1; p < lower_parts(); ++p)
            r.lower_found[k] = LowerBound::joined(r.lower_found[k], r.other_parts[k * (lower_parts() - 1) + p - 1]);
      }
    if (file) {
      file_upper(reads);
      file_lower(reads);
    }
  }
  // What expand_and_read's job found, into the bounds' readers in the order of the actions and
  // their successors; each first asks the memory for every slot it will write.
  void file_upper(const Reads& reads) {
    const std::size_t A = std::size_t(m_.num_actions);
    for (std::size_t a = 0; a < A; ++a)
      if (reads.upper_at(a)) hi_.prefetch(hi_reader_, action_reads_[a].upper_found);
    for (std::size_t a = 0; a < A; ++a)
      if (reads.upper_at(a)) hi_.remember(hi_reader_, action_reads_[a].upper_found);
  }
  void file_lower(const Reads& reads) {
    const std::size_t A = std::size_t(m_.num_actions);
    if (reads.lower) {
      for (std::size_t a = 0; a < A; ++a) lo_.prefetch(lo_reader_, action_reads_[a].lower_found);
      for (std::size_t a = 0; a < A; ++a) lo_.remember(lo_reader_, action_reads_[a].lower_found);
    }
    if (reads.lower_also_at) lo_.remember(lo_reader_, at_b_);
  }
  const std::vector<LowerBound::Found>& lower_found(int a) const { return action_reads_[std::size_t(a)].lower_found; }
  double q_upper(const Node& n, int a) const {
    double v = 0;
    const NodeAction& na = n.action[std::size_t(a)];
    for (std::size_t k = 0; k < na.next.size(); ++k) v += na.next[k].probability * na.upper[k];
    return na.reward + m_.discount * v;
  }

  // b_key: b's belief_hash.
  void explore(const SparseVector& b, std::uint64_t b_key, int depth) {
    if (stop_requested() || depth >= opt_.max_depth) return;
    const double threshold = trial_epsilon_ * std::pow(m_.discount, -depth);
    if (hi_.value(b, b_key, hi_reader_) - lo_.value(b, b_key, lo_reader_) <= threshold) return;
    Node& n = node_at(depth);
    expand_and_read(b, n, false, {});
    // IE-MAX: the action whose upper bound is highest.
    int best_a = 0;
    double best_q = -std::numeric_limits<double>::infinity();
    for (int a = 0; a < m_.num_actions; ++a) {
      const double q = q_upper(n, a);
      if (q > best_q) {
        best_q = q;
        best_a = a;
      }
    }
    // The observation with the largest weighted excess uncertainty (or one drawn in proportion
    // to it).
    const double next_threshold = threshold / m_.discount;
    const auto& next = n.action[std::size_t(best_a)].next;
    const std::vector<LowerBound::Found>& lower = lower_found(best_a);
    excess_.resize(next.size());
    double best_excess = 0, total_excess = 0;
    std::optional<std::size_t> pick;
    for (std::size_t k = 0; k < next.size(); ++k) {
      // The merged observations' mixture is no belief the system can be in: never descended to.
      excess_[k] = next[k].merged() ? 0.0
                                    : next[k].probability *
                                          (n.action[std::size_t(best_a)].upper[k] - lower[k].value() - next_threshold);
      if (excess_[k] > 0) total_excess += excess_[k];
      if (excess_[k] > best_excess) {
        best_excess = excess_[k];
        pick = k;
      }
    }
    if (opt_.sample_observations && total_excess > 0) {
      double u = std::uniform_real_distribution<double>(0.0, total_excess)(rng_);
      for (std::size_t k = 0; k < next.size(); ++k)
        if (excess_[k] > 0 && (u -= excess_[k]) <= 0) {
          pick = k;
          break;
        }
    }
    const bool descended = pick.has_value();
    bool successors_kept = true;
    if (descended) {
      NodeAction& chosen = n.action[std::size_t(best_a)];
      const std::uint64_t down_key = chosen.key[*pick];
      // The node keeps its successors for the backup while the trial's levels together hold
      // fewer than kept_entries_cap_ belief entries. Past that, only the one descended to is
      // kept, and the backup computes the others again (the same beliefs, in the same order, so
      // the solve is the same either way).
      const auto [beliefs, entries] = successors_held(n);
      if (kept_entries_ + entries <= kept_entries_cap_) {
        kept_entries_ += entries;
        kept_beliefs_ += beliefs;
        kept_beliefs_peak_ = std::max(kept_beliefs_peak_, kept_beliefs_);
        explore(chosen.next[*pick].belief, down_key, depth + 1);
        kept_entries_ -= entries;
        kept_beliefs_ -= beliefs;
      } else {
        SparseVector down = std::move(chosen.next[*pick].belief);
        recycle(n);
        successors_kept = false;
        explore(down, down_key, depth + 1);
        recycle(std::move(down), chosen.expanded_by);
      }
      // Past the deadline or the work budget the trial still backs up on its way out (that is
      // where it gains), but gives up if that would overrun the deadline by more than 5%.
      if (opt_.stop.cancelled() || opt_.stop.past_deadline(0.05 * opt_.stop.deadline_span_s().value_or(0) + 0.1))
        return;
    }
    backup(b, b_key, n, best_a, successors_kept);
    // A level past kept_successors_mb does not hold on to what its backup computed again.
    if (!successors_kept) recycle(n);
  }

  // How many successor beliefs n holds, and their entries.
  std::pair<std::size_t, std::size_t> successors_held(const Node& n) const {
    std::size_t beliefs = 0, entries = 0;
    for (const NodeAction& na : n.action) {
      beliefs += na.next.size();
      for (const Successor& x : na.next) entries += x.belief.size();
    }
    return {beliefs, entries};
  }

  // Between trials (within a tenth of the backups), back up the upper bound at a few corners (the
  // beliefs certain of one state), round robin: the sawtooth interpolates from the corners, so a
  // loose corner (FIB's) keeps every belief near it loose however many points are added there.
  void sweep_corners() {
    const int n = std::min(m_.num_states, kCornersPerTrial);
    for (int k = 0; k < n && !stop_requested(); ++k) {
      if (hi_.frozen()) return;
      const int s = next_corner_;
      next_corner_ = (next_corner_ + 1) % m_.num_states;
      SparseVector e;
      e.index = {s};
      e.value = {1.0};
      Node& node = for_new_belief(corner_node_);
      expand_and_read(e, node, false, {.lower = false});
      double v_up = -std::numeric_limits<double>::infinity();
      for (int a = 0; a < m_.num_actions; ++a) v_up = std::max(v_up, q_upper(node, a));
      hi_.add(e, v_up);
      bounds_changed();
      ++backups_;
    }
  }

  // `explored` is the action whose successors the trial went through: only its successors'
  // upper values are recomputed; the others keep the values computed on the way down, which
  // are still upper bounds (bounds only tighten), so the backup stays sound. The node still has
  // b's successors from the way down (`successors_kept`) unless the trial's levels outgrew their
  // memory; then they are computed again, in the same order, so the upper values still fit.
  void backup(const SparseVector& b, std::uint64_t b_key, Node& n, int explored, bool successors_kept) {
    // Upper bound: V_up(b) = max_a R(b,a) + γ Σ_o P(o|b,a) V_up(b^{a,o}).
    const Reads reads{.upper_of = explored,
                      .lower_also_at = &b,
                      .lower_also_key = b_key,
                      .vector_room = blocked_ ? nullptr : &vector_room_};
    expand_and_read(b, n, successors_kept, reads, /*file=*/false);
    const LowerBound::Found at_b = at_b_;  // the lower bound at b itself
    double v_up = -std::numeric_limits<double>::infinity();
    for (int a = 0; a < m_.num_actions; ++a) v_up = std::max(v_up, q_upper(n, a));

    // Lower bound: choose the action by its backed-up lower value (sparse dot products),
    // then build that one alpha vector densely.
    double best_q = -std::numeric_limits<double>::infinity();
    int best_a = 0;
    for (int a = 0; a < m_.num_actions; ++a) {
      double q = n.action[std::size_t(a)].reward;
      const auto& next = n.action[std::size_t(a)].next;
      const std::vector<LowerBound::Found>& lower = lower_found(a);
      for (std::size_t k = 0; k < next.size(); ++k) q += m_.discount * next[k].probability * lower[k].value();
      if (q > best_q) {
        best_q = q;
        best_a = a;
      }
    }
    ++backups_;
    // Filing the answers and adding b's upper value touch nothing the vector's build reads: the
    // first members into its job do them (the upper bound's answers filed before it changes),
    // before their grains, which the others then even out.
    std::atomic<int> next_tail{0};
    const auto alongside = [&](int) {
      for (int i; (i = next_tail.fetch_add(1, std::memory_order_relaxed)) < 2;)
        if (i == 0) {
          file_upper(reads);
          hi_.add(b, b_key, v_up);
        } else {
          file_lower(reads);
        }
    };
    if (!(best_q > at_b.value() + 1e-10)) {  // nothing to gain here
      alongside(0);
    } else {
      // For observations b cannot produce any vector is sound: b's own, or the merged ones' when
      // there are merged ones (they are the observations not listed, and those are all theirs).
      const auto& nexts = n.action[std::size_t(best_a)].next;
      const std::vector<LowerBound::Found>& choice = lower_found(best_a);
      const bool merged = !nexts.empty() && nexts.back().merged();
      const std::size_t fallback = merged ? choice.back().index() : at_b.index();
      std::vector<std::size_t>& by_o = by_o_;
      by_o.assign(std::size_t(m_.num_observations), fallback);
      for (std::size_t k = 0; k < nexts.size(); ++k)
        if (!nexts[k].merged()) by_o[std::size_t(nexts[k].observation)] = choice[k].index();
      std::vector<std::uint32_t> used;  // what a closed policy must keep with α
      if (opt_.closed_policy)
        for (const LowerBound::Found& f : choice) used.push_back(std::uint32_t(f.index()));
      lo_.add(backed_up_vector(b, n, best_a, by_o, alongside), best_a, b, b_key, std::move(used), &lo_reader_);
    }
    bounds_changed();
  }

  // g(s') = Σ_o O(o|s',a) α_{i(o)}(s');  α(s) = R(s,a) + γ Σ_s' T(s'|s,a) g(s'). On a model
  // with blocks (a MOMDP's fully observed part), α is computed on the blocks b touches only and
  // holds the floor R_min / (1-γ) elsewhere: no entry of any vector is below it (the blind
  // vectors' are not, and a backup of vectors at or above it is not), so α stays a lower bound.
  // Each member first calls alongside(member) (with no team job, the caller once); then the
  // states (or blocks) go to the team in grains, to whichever member is free.
  template <class Alongside>
  AlphaVector backed_up_vector(const SparseVector& b, const Node& n, int a, const std::vector<std::size_t>& by_o,
                               const Alongside& alongside) {
    const SparseMatrix& Z = m_.Z[std::size_t(a)];
    const SparseMatrix& T = m_.T[std::size_t(a)];
    // The vector's stamp, fresh in every member's g_stamp (cleared when the count wraps round).
    if (++vector_stamp_ == 0) {
      for (auto& w : workers_) std::fill(w->g_stamp.begin(), w->g_stamp.end(), 0u);
      vector_stamp_ = 1;
    }
    const std::uint32_t stamp = vector_stamp_;
    auto entry = [&](int s, Worker& w) {
      auto g = [&](int sp) {
        if (w.g_stamp[std::size_t(sp)] == stamp) return w.g[std::size_t(sp)];
        double v = 0;
        for (int k = Z.row_begin(sp); k < Z.row_end(sp); ++k)
          v += Z.value[std::size_t(k)] * double(lo_.alpha(by_o[std::size_t(Z.index[std::size_t(k)])])[sp]);
        w.g_stamp[std::size_t(sp)] = stamp;
        return w.g[std::size_t(sp)] = v;
      };
      double v = 0;
      for (int k = T.row_begin(s); k < T.row_end(s); ++k) v += T.value[std::size_t(k)] * g(T.index[std::size_t(k)]);
      return m_.R(s, a) + m_.discount * v;
    };
    // `count` items of `per_item` entries each, handed out in grains of about kStatesPerGrain
    // entries to whichever member is free; small vectors are not worth a hand-off.
    const auto share = [&](std::size_t count, std::size_t per_item, const auto& job) {
      if (count * per_item < kStatesWorthSharing) {
        alongside(0);
        for (std::size_t i = 0; i < count; ++i) job(0, i);
      } else {
        team_.for_each_after(alongside, count, std::max<std::size_t>(1, kStatesPerGrain / per_item), job);
      }
    };
    if (!blocked_) {  // one block of every state, rounded down by the members as they go
      AlphaVector::Values values = std::move(vector_room_);  // sized in the backup's reads
      if (values.size() != std::size_t(m_.num_states)) values = AlphaVector::Values(std::size_t(m_.num_states));
      share(values.size(), 1,
            [&](int t, std::size_t s) { values[s] = round_down(entry(int(s), *workers_[std::size_t(t)])); });
      return AlphaVector(std::move(values));
    }
    const int size = m_.block_size;
    // b's blocks and those of its successors under every action: a vector also says something
    // where one step leads, which the next backups there use.
    std::vector<int> blocks;
    auto touch = [&](const SparseVector& v) {
      for (const int s : v.index)
        if (blocks.empty() || blocks.back() != s / size) blocks.push_back(s / size);
    };
    touch(b);
    for (const NodeAction& na : n.action)
      for (const Successor& x : na.next) touch(x.belief);
    std::sort(blocks.begin(), blocks.end());
    blocks.erase(std::unique(blocks.begin(), blocks.end()), blocks.end());
    AlphaVector::Values values(blocks.size() * std::size_t(size));
    share(blocks.size(), std::size_t(size), [&](int t, std::size_t j) {
      Worker& w = *workers_[std::size_t(t)];
      for (int i = 0; i < size; ++i)
        values[j * std::size_t(size) + std::size_t(i)] = round_down(entry(blocks[j] * size + i, w));
    });
    return AlphaVector(m_.num_states, size, floor_, blocks, std::move(values));
  }

  const Pomdp& m_;
  SolverOptions opt_;
  Team team_;
  std::vector<std::unique_ptr<Worker>> workers_;  // [member]
  const bool blocked_ =
      opt_.blocks && m_.block_size > 0 && m_.block_size < m_.num_states&& m_.num_states % m_.block_size == 0;
  const float floor_ = round_down(m_.R.minCoeff() / (1.0 - m_.discount));
  const bool split_lower_reads_ = members() > 1 && std::size_t(m_.num_states) >= kStatesWorthSplitting;
  LowerBound lo_;
  UpperBound hi_;
  SparseVector b0_;
  Node corner_node_;        // sweep_corners'
  std::deque<Node> nodes_;  // [depth] (node_at); a deque, so a deeper level added keeps the others in place
  std::uint64_t b0_key_ = 0;
  Clock::time_point t0_;
  SolverProgress p_{0, -std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(), 0, 0, 0, 0};
  std::atomic<long> backups_{0};  // read by the work budget's checks
  SolveStatus status_ = SolveStatus::BudgetSpent;
  std::size_t lo_pruned_ = 0, hi_pruned_ = 1;
  double last_report_ = -1e9;
  long plain_backups_ = 0, gap_backups_ = 0;
  double trial_epsilon_ = 0;
  const std::size_t spare_cap_ =
      std::max<std::size_t>(16, std::size_t(m_.num_actions) * std::size_t(m_.num_observations));
  // Belief entries (an index and a value, 12 bytes) the levels of a trial keep for their
  // backups (SolverOptions::kept_successors_mb).
  const std::size_t kept_entries_cap_ =
      std::size_t((opt_.kept_successors_mb < 0 ? opt_.memory_mb / 10 : opt_.kept_successors_mb) * 1024 * 1024 / 12);
  std::size_t kept_entries_ = 0, kept_beliefs_ = 0, kept_beliefs_peak_ = 0;
  // The levels the trial under way has used, and those that may hold beliefs (keep_levels_within_memory).
  std::size_t levels_in_trial_ = 0, levels_holding_ = 0;
  // The bounds' readers (see the class comment).
  LowerBound::Reader lo_reader_;
  UpperBound::Reader hi_reader_;
  // Scratch of the node under way: what expand_and_read found at each successor [a][k] and at
  // the node's own belief (at_b_, taken by the first member out of actions), where each
  // action's reads stand, and the weighted excess of each successor.
  std::unique_ptr<ActionReads[]> action_reads_ = std::make_unique<ActionReads[]>(std::size_t(m_.num_actions));
  LowerBound::Found at_b_;
  alignas(64) std::atomic<std::uint64_t> own_belief_job_{0};  // the last job whose at_b_ a member took
  std::uint64_t jobs_ = 0;          // expand_and_read's jobs so far, numbering what belongs to each
  std::uint32_t vector_stamp_ = 0;  // backed_up_vector's, for Worker::g_stamp
  std::vector<double> excess_;
  std::vector<std::size_t> by_o_;    // backup's: the vector each observation's successor took
  AlphaVector::Values vector_room_;  // Reads::vector_room
  std::mt19937_64 rng_{0x5eed};      // SolverOptions::sample_observations
  static constexpr int kCornersPerTrial = 16;
  static constexpr double kCornerShare = 0.1;  // of the backups, at most, for corner sweeps
  // Below this many state updates a backed-up vector is built on the calling thread alone.
  static constexpr std::size_t kStatesWorthSharing = 512;
  static constexpr std::size_t kStatesPerGrain = 256;
  // Below this many states expand_and_read keeps a lower-bound read in one item (lower_parts).
  static constexpr std::size_t kStatesWorthSplitting = 512;
  int next_corner_ = 0;
  long corner_backups_ = 0;
};

}  // namespace

SolveResult solve_hsvi(const Pomdp& m, const SolverOptions& options) {
  if (!(m.discount < 1.0))
    throw std::invalid_argument("discount " + std::to_string(m.discount) +
                                ": the infinite-horizon solver needs a discount below 1 (this file is meant for a "
                                "finite-horizon or undiscounted solver)");
  if (m.num_states == 0 || m.num_actions == 0) throw std::invalid_argument("the model has no states or no actions");
  if (m.num_actions >= 1 << kExpansionBits)
    throw std::invalid_argument(std::to_string(m.num_actions) + " actions: the solver takes fewer than 2^24");
  return Hsvi(m, options).run();
}

}  // namespace aspectlab::pomdp
