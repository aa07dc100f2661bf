// Heuristic Search Value Iteration, HSVI2 (Smith & Simmons 2004, 2005), as Sec. 5.1.1 uses it:
// depth-first trials from b0 that pick the action with the best upper bound (IE-MAX) and the
// observation with the largest weighted excess uncertainty
//   P(o|b,a) · (width(b^{a,o}) - ε γ^{-(t+1)}),
// with point-based backups of both bounds on the way back. Anytime: it stops at the target
// gap at b0, at the deadline or when cancelled, and reports progress at a bounded rate.
#pragma once
#include <atomic>
#include <functional>
#include <string>

#include "core/pomdp/bounds.hpp"

namespace aspectlab::pomdp {

struct SolverProgress {
  double time_s = 0;
  double lower = 0, upper = 0;  // bounds at b0 (the best seen so far: they never loosen)
  std::size_t alpha_vectors = 0, upper_points = 0;
  long trials = 0, backups = 0;
  double memory_mb = 0;  // held by the two bounds
};

struct SolverOptions {
  double timeout_s = 60;
  double precision = 1e-3;  // target gap at b0
  const std::atomic<bool>* cancel = nullptr;
  std::function<void(const SolverProgress&)> progress;
  double progress_interval_s = 0.5;
  int max_depth = 2000;
  // A trial aims at max(precision, gap_fraction × the gap at b0); 0 gives plain HSVI2, whose
  // trials always aim at the final precision.
  double gap_fraction = 0.0;
  bool alternate_trials = false;  // with gap_fraction: half the time goes to plain trials
  // Between trials, back up the upper bound at corners (a tenth of the time at most): not in
  // Smith & Simmons' HSVI2, so plain "hsvi2" leaves it off.
  bool corner_sweeps = false;
  // The bounds' memory budget: past a third of it the upper bound stops adding points; past
  // two thirds the lower bound drops its oldest vectors. Either way both stay valid bounds.
  double memory_mb = 384;
};

// The named variants: "hsvi2" (every trial aims at the final precision, as Smith & Simmons),
// "hsvi2-gap" (trials aim at half the gap still open), "hsvi2-mixed" (the default: the two
// kinds of trial share the time); the last two also sweep the corners. Throws std::invalid_argument for another name.
inline constexpr const char* kDefaultAlgorithm = "hsvi2-mixed";
void set_algorithm(SolverOptions& o, std::string_view name);

enum class SolveStatus { Converged, Timeout, Cancelled };
std::string_view to_string(SolveStatus s);

struct SolveResult {
  SolveStatus status = SolveStatus::Timeout;
  SolverProgress final;
  Policy policy;
};

// Throws std::invalid_argument for a model this infinite-horizon solver cannot solve
// (discount of 1 or more).
SolveResult solve_hsvi(const Pomdp& m, const SolverOptions& options);

}  // namespace aspectlab::pomdp
