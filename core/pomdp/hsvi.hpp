// Heuristic Search Value Iteration, HSVI2 (Smith & Simmons 2004, 2005), as Sec. 5.1.1 uses it:
// depth-first trials from b0 that pick the action with the best upper bound (IE-MAX) and the
// observation with the largest weighted excess uncertainty
//   P(o|b,a) · (width(b^{a,o}) - ε γ^{-(t+1)}),
// with point-based backups of both bounds on the way back. Anytime: it stops at the target
// gap at b0 or when its Termination says (a budget of backups, a deadline, a cancel token),
// and reports progress at a bounded rate. Every choice it makes between kinds of work (plain
// and gap trials, corner sweeps) is shared by counts of backups, never by time, so a work
// budget gives the same policy on any machine.
#pragma once
#include <atomic>
#include <functional>
#include <string>

#include "core/pomdp/bounds.hpp"
#include "core/util/termination.hpp"

namespace aspectlab::pomdp {

struct SolverProgress {
  double time_s = 0;
  double lower = 0, upper = 0;  // bounds at b0 (the best seen so far: they never loosen)
  std::size_t alpha_vectors = 0, upper_points = 0;
  long trials = 0, backups = 0;
  double memory_mb = 0;  // held by the two bounds
};

struct SolverOptions {
  // Work counts backups (trial and corner backups alike). The bounds' initialisation is not
  // counted: it runs to its fixed point, or to a fifth of the deadline when there is one, and
  // heeds the cancel token between sweeps.
  Termination stop = Termination::seconds(60);
  double precision = 1e-3;  // target gap at b0
  std::function<void(const SolverProgress&)> progress;
  double progress_interval_s = 0.5;
  int max_depth = 2000;
  // A trial aims at max(precision, gap_fraction × the gap at b0); 0 gives plain HSVI2, whose
  // trials always aim at the final precision.
  double gap_fraction = 0.0;
  bool alternate_trials = false;  // with gap_fraction: half the time goes to plain trials
  // Between trials, back up the upper bound at corners (a tenth of the backups at most): not in
  // Smith & Simmons' HSVI2, so plain "hsvi2" leaves it off.
  bool corner_sweeps = false;
  // Prune the lower bound's vectors by witnesses only (false: fast; the bound on V* is valid, but
  // until the solve converges, acting by the policy may earn less than it: RockSample[4,4] after
  // 500 backups claims 17.92 and earns 7.7), or keep every vector a kept one was built from too
  // (true: acting by the policy earns at least its lower bound at every instant; the set grows,
  // about half the backups per second on Hallway). Policies the lab acts by are closed.
  bool closed_policy = false;
  // The bounds' memory budget: past a third of it the upper bound stops adding points; past
  // two thirds the lower bound drops its oldest vectors. Either way both stay valid bounds.
  double memory_mb = 384;
  // Memory a trial's levels keep their successor beliefs in, for the backups on the way back
  // (negative: a tenth of memory_mb). Past it a level keeps only the belief it descended to,
  // and its backup computes the others again: the same beliefs, so the same solve, more work.
  double kept_successors_mb = -1;
  // Back alpha vectors up over the model's blocks (Pomdp::block_size: a MOMDP's fully observed
  // part) that a belief and its successors touch, instead of over every state: |Y| values per
  // covered x, as SARSOP's mixed observability keeps them. Off by default: on RockSample[11,11]
  // whole vectors reach the better lower bound (bench/results/pomdpx.md).
  bool blocks = false;
  // Threads sharing the work at each belief node of the one sequence of trials: the successors'
  // beliefs and bounds, and the backed-up vector's states (see hsvi.cpp). The bounds change only
  // between those shares, so they are valid at every instant, and a budget of backups gives the
  // same solve on every run and machine for a given thread count. Each thread keeps caches of its
  // own, and the upper bound's cache may keep a value a fresh read would not give, so 1 and 2
  // threads are not promised the same solve (on the shared benchmarks they gave it). 1, the
  // default, is what the benchmark tables compare with one-core solvers.
  int threads = 1;
  // Descend to an observation drawn in proportion to its weighted excess uncertainty instead of
  // the one where it is largest (seeded: the same solve every run). Not in Smith & Simmons.
  bool sample_observations = false;
  // At every belief node, the least likely observations of each action, together at most this
  // share of P(·|b,a), are taken as one (BeliefUpdater::successors' merged successor): the
  // lower bound backs them up with one vector, best at their mixture, and the upper bound uses
  // the corners' interpolation there, which bounds V* at each of them (V* is convex) and so at
  // their weighted sum. Both stay bounds on V*; what is given up is at most this share of the
  // gap per step, and trials do not descend into the mixture. For models whose every reading
  // is a little noisy (2^k observations, most of them nearly impossible, as the lab's learned
  // object models have) this is most of the work; 0, the default, merges none.
  double merged_observation_mass = 0.0;
};

// The named variants: "hsvi2" (every trial aims at the final precision, as Smith & Simmons),
// "hsvi2-gap" (trials aim at half the gap still open), "hsvi2-mixed" (the default: the two
// kinds of trial share the time), "hsvi2-sampled" (hsvi2-mixed drawing each trial's observation
// in proportion to its weighted excess); all but the first also sweep the corners. Throws std::invalid_argument for
// another name.
inline constexpr const char* kDefaultAlgorithm = "hsvi2-mixed";
void set_algorithm(SolverOptions& o, std::string_view name);

// Why the solve ended: the gap reached the precision, or the termination condition said so.
enum class SolveStatus { Converged, BudgetSpent, Deadline, Cancelled };
std::string_view to_string(SolveStatus s);

struct SolveResult {
  SolveStatus status = SolveStatus::BudgetSpent;
  SolverProgress final;
  Policy policy;
};

// Throws std::invalid_argument for a model this infinite-horizon solver cannot solve
// (discount of 1 or more).
SolveResult solve_hsvi(const Pomdp& m, const SolverOptions& options);

}  // namespace aspectlab::pomdp
