#include "core/pomdp/hsvi.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <memory>
#include <mutex>
#include <optional>
#include <random>
#include <shared_mutex>
#include <stdexcept>
#include <thread>

#include "core/pomdp/belief_update.hpp"
#include "core/util/rw_lock.hpp"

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

// What one solver thread owns: its belief arithmetic, what it remembers of the bounds it read,
// and the scratch of its backups.
struct Worker {
  Worker(const Pomdp& m, int index)
      : up(m), g(std::size_t(m.num_states)), g_stamp(std::size_t(m.num_states), 0), index(index), rng(0x5eed + index) {}
  BeliefUpdater up;
  LowerBound::Reader lo;
  UpperBound::Reader hi;
  std::vector<double> g;  // g(s') of the backup under way
  std::vector<std::uint32_t> g_stamp;
  std::uint32_t stamp = 0;
  double trial_epsilon = 0;
  std::vector<double> excess;  // the weighted excess of each successor at the node under way
  // The first thread descends to the observation of largest weighted excess, as HSVI2 does
  // (unless SolverOptions::sample_observations); the others draw it in proportion to that
  // excess, so their trials go where the first's do not. Seeded by the thread's index.
  int index = 0;
  std::mt19937_64 rng;
};

// With several threads (SolverOptions::threads), each runs trials from b0 over the one pair of
// bounds: a thread reads them under a shared lock, a node at a time, and adds what a backup
// found under the exclusive lock; pruning and the memory budget take the exclusive lock too.
// Bounds only tighten and every addition is a valid bound, so the bounds are valid at every
// instant whatever the interleaving. With one thread nothing is locked and the solve is the
// single-threaded one, step for step.
class Hsvi {
 public:
  Hsvi(const Pomdp& m, const SolverOptions& o) : m_(m), opt_(o), t0_(Clock::now()) {
    b0_ = SparseVector::from_dense(m.initial);
    lo_.keep_what_vectors_were_built_from(o.closed_policy);
    // With a deadline, initialisation gets a fifth of it, half for each bound; either way it
    // stops at once on cancel.
    const auto& span = o.stop.deadline_span_s();
    const auto phase = [&](double share) {
      return span ? o.stop.without_work().with_deadline(std::max(0.025, share * *span)) : o.stop.without_work();
    };
    lo_.init_blind(m, phase(0.1));
    hi_.init_fib(m, phase(0.1));
    lo_pruned_ = lo_.size();
    record();
  }

  SolveResult run() {
    const int threads = std::max(1, opt_.threads);
    std::vector<std::unique_ptr<Worker>> workers;
    for (int k = 0; k < threads; ++k) workers.push_back(std::make_unique<Worker>(m_, k));
    std::vector<std::thread> others;
    for (int k = 1; k < threads; ++k) others.emplace_back([&, k] { trials(*workers[std::size_t(k)]); });
    trials(*workers[0]);
    for (auto& t : others) t.join();
    SolveResult r;
    r.status = status_;
    record();
    report(true);
    r.final = p_;
    r.policy = std::move(lo_).take_policy();
    return r;
  }

 private:
  using Exclusive = std::lock_guard<RwLock>;
  using Shared = std::shared_lock<RwLock>;

  // Trials until the gap closes or the termination condition says stop (any thread's finding
  // ends every thread's loop at its next trial).
  void trials(Worker& w) {
    for (;;) {
      bool plain = false;
      {
        Exclusive lock(bounds_);
        if (done_) return;
        if (gap() <= opt_.precision) {
          status_ = SolveStatus::Converged;
          done_ = true;
          return;
        }
        if (const StopCause c = opt_.stop.check(backups_); c != StopCause::None) {
          status_ = c == StopCause::Cancelled  ? SolveStatus::Cancelled
                    : c == StopCause::Deadline ? SolveStatus::Deadline
                                               : SolveStatus::BudgetSpent;
          done_ = true;
          return;
        }
        // The trial's target: the final precision, or a fraction of the gap still open at b0 when
        // that is larger, so early trials stay shallow and the bounds tighten sooner. With
        // alternate_trials, plain trials (aiming at the final precision, so deep rewards as in
        // Tag are still found) and gap trials (shallow, tightening the bounds sooner) share the
        // work equally, counted in backups: the next trial is of the kind that has had fewer.
        plain = opt_.alternate_trials && plain_backups_ < gap_backups_;
        w.trial_epsilon = plain ? opt_.precision : std::max(opt_.precision, opt_.gap_fraction * gap());
      }
      const long trial_start = backups_;
      explore(b0_, 0, w);
      bool sweep = false;
      {
        Exclusive lock(bounds_);
        (plain ? plain_backups_ : gap_backups_) += backups_ - trial_start;
        sweep = opt_.corner_sweeps && double(corner_backups_) <= kCornerShare * double(backups_);
      }
      if (sweep) {
        const long sweep_start = backups_;
        sweep_corners(w);
        Exclusive lock(bounds_);
        corner_backups_ += backups_ - sweep_start;
      }
      Exclusive lock(bounds_);
      ++p_.trials;
      record();
      if (lo_.size() > 2 * lo_pruned_) {
        lo_.prune(b0_);
        lo_pruned_ = std::max<std::size_t>(lo_.size(), 16);
      }
      if (hi_.size() > 2 * hi_pruned_) {
        hi_.prune();
        hi_pruned_ = std::max<std::size_t>(hi_.size(), 16);
      }
      keep_within_memory();
      if (parallel_) hi_.sort_for_readers();
      report(false);
    }
  }

  double elapsed() const { return std::chrono::duration<double>(Clock::now() - t0_).count(); }
  bool stop_requested() const { return opt_.stop.should_stop(backups_); }
  double gap() const { return p_.upper - p_.lower; }

  void keep_within_memory() {
    const double mb = 1024.0 * 1024.0;
    if (!hi_.frozen() && double(hi_.bytes()) > opt_.memory_mb * mb / 3) {
      hi_.prune();
      if (double(hi_.bytes()) > opt_.memory_mb * mb / 3) hi_.freeze();
    }
    if (double(lo_.bytes()) > opt_.memory_mb * mb * 2 / 3) {
      lo_.prune(b0_);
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

  struct Node {
    std::vector<std::vector<Successor>> next;  // [a]
    std::vector<double> reward;                // R(b,a)
    std::vector<std::vector<double>> upper;    // [a][k]: V_up at next[a][k], as last computed
  };

  Node expand(const SparseVector& b, Worker& w) const {
    Node n;
    n.next.resize(std::size_t(m_.num_actions));
    n.reward.resize(std::size_t(m_.num_actions));
    n.upper.resize(std::size_t(m_.num_actions));
    for (int a = 0; a < m_.num_actions; ++a) {
      n.next[std::size_t(a)] = w.up.successors(b, a);
      n.reward[std::size_t(a)] = w.up.reward(b, a);
    }
    return n;
  }

  // Recomputes the successors' upper values of action a, and returns Q_up(b, a).
  double refresh_upper(Node& n, int a, Worker& w) const {
    auto& next = n.next[std::size_t(a)];
    auto& up = n.upper[std::size_t(a)];
    up.resize(next.size());
    for (std::size_t k = 0; k < next.size(); ++k) up[k] = hi_.value(next[k].belief, w.hi);
    return q_upper(n, a);
  }
  double q_upper(const Node& n, int a) const {
    double v = 0;
    const auto& next = n.next[std::size_t(a)];
    for (std::size_t k = 0; k < next.size(); ++k) v += next[k].probability * n.upper[std::size_t(a)][k];
    return n.reward[std::size_t(a)] + m_.discount * v;
  }

  void explore(const SparseVector& b, int depth, Worker& w) {
    if (stop_requested() || depth >= opt_.max_depth) return;
    const double threshold = w.trial_epsilon * std::pow(m_.discount, -depth);
    {
      Shared lock(bounds_);
      if (hi_.value(b, w.hi) - lo_.value(b, w.lo) <= threshold) return;
    }
    Node n = expand(b, w);
    int best_a = 0;
    std::optional<SparseVector> pick;
    {
      Shared lock(bounds_);
      // IE-MAX: the action whose upper bound is highest.
      double best_q = -std::numeric_limits<double>::infinity();
      for (int a = 0; a < m_.num_actions; ++a) {
        const double q = refresh_upper(n, a, w);
        if (q > best_q) {
          best_q = q;
          best_a = a;
        }
      }
      // The observation with the largest weighted excess uncertainty (or, on a thread after the
      // first, one drawn in proportion to it).
      const double next_threshold = threshold / m_.discount;
      double best_excess = 0, total_excess = 0;
      const auto& next = n.next[std::size_t(best_a)];
      std::vector<double>& excess = w.excess;  // the worker's: no allocation per node
      excess.assign(next.size(), 0.0);
      for (std::size_t k = 0; k < next.size(); ++k) {
        excess[k] =
            next[k].probability * (n.upper[std::size_t(best_a)][k] - lo_.value(next[k].belief, w.lo) - next_threshold);
        if (excess[k] > 0) total_excess += excess[k];
        if (excess[k] > best_excess) {
          best_excess = excess[k];
          pick = next[k].belief;
        }
      }
      if ((w.index > 0 || opt_.sample_observations) && total_excess > 0) {
        double u = std::uniform_real_distribution<double>(0.0, total_excess)(w.rng);
        for (std::size_t k = 0; k < next.size(); ++k)
          if (excess[k] > 0 && (u -= excess[k]) <= 0) {
            pick = next[k].belief;
            break;
          }
      }
    }
    if (pick) {
      // Deep trials would hold every level's successor beliefs: free them while descending and
      // compute them again for the backup (the same order, so the cached upper values still fit).
      for (auto& v : n.next) std::vector<Successor>().swap(v);
      explore(*pick, depth + 1, w);
      // Past the deadline or the work budget the trial still backs up on its way out (that is
      // where it gains), but gives up if that would overrun the deadline by more than 5%.
      if (opt_.stop.cancelled() || opt_.stop.past_deadline(0.05 * opt_.stop.deadline_span_s().value_or(0) + 0.1))
        return;
      for (int a = 0; a < m_.num_actions; ++a) n.next[std::size_t(a)] = w.up.successors(b, a);
    }
    backup(b, n, best_a, w);
  }

  // Between trials (within a tenth of the backups), back up the upper bound at a few corners (the
  // beliefs certain of one state), round robin: the sawtooth interpolates from the corners, so a
  // loose corner (FIB's) keeps every belief near it loose however many points are added there.
  void sweep_corners(Worker& w) {
    const int n = std::min(m_.num_states, kCornersPerTrial);
    for (int k = 0; k < n && !stop_requested(); ++k) {
      int s = 0;
      {
        Exclusive lock(bounds_);
        if (hi_.frozen()) return;
        s = next_corner_;
        next_corner_ = (next_corner_ + 1) % m_.num_states;
      }
      SparseVector e;
      e.index = {s};
      e.value = {1.0};
      Node node = expand(e, w);
      double v_up = -std::numeric_limits<double>::infinity();
      {
        Shared lock(bounds_);
        for (int a = 0; a < m_.num_actions; ++a) v_up = std::max(v_up, refresh_upper(node, a, w));
      }
      Exclusive lock(bounds_);
      hi_.add(e, v_up);
      if (parallel_) hi_.sort_for_readers();
      ++backups_;
    }
  }

  // `explored` is the action whose successors the trial went through: only its successors'
  // upper values are recomputed; the others keep the values computed on the way down, which
  // are still upper bounds (bounds only tighten), so the backup stays sound.
  void backup(const SparseVector& b, Node& n, int explored, Worker& w) {
    double v_up = -std::numeric_limits<double>::infinity();
    std::optional<AlphaVector> alpha;
    int best_a = 0;
    std::vector<std::uint32_t> used;  // what a closed policy must keep with α
    std::uint32_t epoch = 0;
    {
      Shared lock(bounds_);
      epoch = lo_.epoch();
      // Upper bound: V_up(b) = max_a R(b,a) + γ Σ_o P(o|b,a) V_up(b^{a,o}).
      refresh_upper(n, explored, w);
      for (int a = 0; a < m_.num_actions; ++a) v_up = std::max(v_up, q_upper(n, a));

      // Lower bound: choose the action by its backed-up lower value (sparse dot products),
      // then build that one alpha vector densely.
      double best_q = -std::numeric_limits<double>::infinity();
      std::vector<std::vector<std::size_t>> choice(std::size_t(m_.num_actions));
      for (int a = 0; a < m_.num_actions; ++a) {
        double q = n.reward[std::size_t(a)];
        for (const Successor& s : n.next[std::size_t(a)]) {
          const std::size_t i = lo_.best(s.belief, w.lo);
          choice[std::size_t(a)].push_back(i);
          q += m_.discount * s.probability * lo_.alpha(i).dot(s.belief);
        }
        if (q > best_q) {
          best_q = q;
          best_a = a;
        }
      }
      if (best_q > lo_.value(b, w.lo) + 1e-10) {         // else nothing to gain here
        const std::size_t fallback = lo_.best(b, w.lo);  // for observations b cannot produce: any vector is sound
        std::vector<std::size_t> by_o(std::size_t(m_.num_observations), fallback);
        const auto& nexts = n.next[std::size_t(best_a)];
        for (std::size_t k = 0; k < nexts.size(); ++k)
          by_o[std::size_t(nexts[k].observation)] = choice[std::size_t(best_a)][k];
        if (opt_.closed_policy)
          for (const std::size_t i : choice[std::size_t(best_a)]) used.push_back(std::uint32_t(i));
        alpha = backed_up_vector(b, n, best_a, by_o, w);
      }
    }
    Exclusive lock(bounds_);
    ++backups_;
    hi_.add(b, v_up);
    // A prune between the read and now renumbered the vectors α was built from: drop α (it is
    // still a lower bound, but a closed policy could not name what it was built from).
    if (alpha && lo_.epoch() == epoch) lo_.add(std::move(*alpha), best_a, b, std::move(used));
    if (parallel_) hi_.sort_for_readers();
  }

  // g(s') = Σ_o O(o|s',a) α_{i(o)}(s');  α(s) = R(s,a) + γ Σ_s' T(s'|s,a) g(s'). On a model
  // with blocks (a MOMDP's fully observed part), α is computed on the blocks b touches only and
  // holds the floor R_min / (1-γ) elsewhere: no entry of any vector is below it (the blind
  // vectors' are not, and a backup of vectors at or above it is not), so α stays a lower bound.
  AlphaVector backed_up_vector(const SparseVector& b, const Node& n, int a, const std::vector<std::size_t>& by_o,
                               Worker& w) const {
    const SparseMatrix& Z = m_.Z[std::size_t(a)];
    const SparseMatrix& T = m_.T[std::size_t(a)];
    auto g = [&](int sp) {
      if (w.g_stamp[std::size_t(sp)] == w.stamp) return w.g[std::size_t(sp)];
      double v = 0;
      for (int k = Z.row_begin(sp); k < Z.row_end(sp); ++k)
        v += Z.value[std::size_t(k)] * double(lo_.alpha(by_o[std::size_t(Z.index[std::size_t(k)])])[sp]);
      w.g_stamp[std::size_t(sp)] = w.stamp;
      return w.g[std::size_t(sp)] = v;
    };
    auto entry = [&](int s) {
      double v = 0;
      for (int k = T.row_begin(s); k < T.row_end(s); ++k) v += T.value[std::size_t(k)] * g(T.index[std::size_t(k)]);
      return m_.R(s, a) + m_.discount * v;
    };
    if (++w.stamp == 0) {  // wrapped round: no entry may look fresh
      std::fill(w.g_stamp.begin(), w.g_stamp.end(), 0u);
      w.stamp = 1;
    }
    if (!blocked_) {
      Eigen::VectorXd alpha(m_.num_states);
      for (int s = 0; s < m_.num_states; ++s) alpha[s] = entry(s);
      return to_alpha(alpha);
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
    for (const auto& next : n.next)
      for (const Successor& x : next) touch(x.belief);
    std::sort(blocks.begin(), blocks.end());
    blocks.erase(std::unique(blocks.begin(), blocks.end()), blocks.end());
    std::vector<float> values;
    values.reserve(blocks.size() * std::size_t(size));
    for (const int k : blocks)
      for (int s = k * size; s < (k + 1) * size; ++s) values.push_back(round_down(entry(s)));
    return AlphaVector(m_.num_states, size, floor_, blocks, std::move(values));
  }

  const Pomdp& m_;
  SolverOptions opt_;
  const bool parallel_ = opt_.threads > 1;
  const bool blocked_ =
      opt_.blocks && m_.block_size > 0 && m_.block_size < m_.num_states&& m_.num_states % m_.block_size == 0;
  const float floor_ = round_down(m_.R.minCoeff() / (1.0 - m_.discount));
  mutable RwLock bounds_{parallel_};  // guards the bounds and everything below
  LowerBound lo_;
  UpperBound hi_;
  SparseVector b0_;
  Clock::time_point t0_;
  SolverProgress p_{0, -std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(), 0, 0, 0, 0};
  std::atomic<long> backups_{0};  // read without the lock by the work budget's checks
  SolveStatus status_ = SolveStatus::BudgetSpent;
  bool done_ = false;
  std::size_t lo_pruned_ = 0, hi_pruned_ = 1;
  double last_report_ = -1e9;
  long plain_backups_ = 0, gap_backups_ = 0;
  static constexpr int kCornersPerTrial = 16;
  static constexpr double kCornerShare = 0.1;  // of the backups, at most, for corner sweeps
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
  return Hsvi(m, options).run();
}

}  // namespace aspectlab::pomdp
