// The solver with a team of threads sharing each node's work (SolverOptions::threads): the same
// validity checks as the single-threaded solve's, at every instant and at the end, and the same
// solve on every run and for every thread count. Also built alone as solver_threads_tests, which `./lab test` runs
// under ThreadSanitizer.
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "../../support/pomdp_files.hpp"
#include "../../support/random_pomdp.hpp"
#include "core/pomdp/evaluate.hpp"
#include "core/pomdp/hsvi.hpp"
#include "core/pomdp/pomdp_format.hpp"

namespace aspectlab::pomdp {
namespace {

SolverOptions threaded(std::int64_t backups, double precision, int threads = 2) {
  SolverOptions o;
  o.stop = Termination::work(backups);
  o.precision = precision;
  o.threads = threads;
  return o;
}

TEST(HsviThreads, TwoThreadsBracketTheExactValueOfTiger) {
  const SolveResult r = solve_hsvi(parse_pomdp(testing::kTigerPomdp, "tiger.pomdp"), threaded(200'000, 1e-3));
  EXPECT_EQ(r.status, SolveStatus::Converged);
  EXPECT_LE(r.final.upper - r.final.lower, 1e-3);
  EXPECT_LE(r.final.lower, 19.3721 + 1e-6);  // V*(b0) = 19.3716 ± 0.0005
  EXPECT_GE(r.final.upper, 19.3711 - 1e-6);
}

TEST(HsviThreads, TwoThreadsBracketExactValuesOfSmallRandomPomdps) {
  for (std::uint64_t seed = 1; seed <= 6; ++seed)
    for (const bool blocks : {false, true}) {
      SCOPED_TRACE(::testing::Message() << "seed " << seed << (blocks ? ", blocks of 2" : ""));
      Pomdp m = random_pomdp(seed, 4, 2, 2, 0.5);
      const int H = 10;
      const auto [vh, lo, hi] = exact_bracket(m, H);
      m.block_size = 2;
      SolverOptions o = threaded(200'000, 1e-5);
      o.blocks = blocks;
      const SolveResult r = solve_hsvi(m, o);
      EXPECT_EQ(r.status, SolveStatus::Converged);
      EXPECT_LE(r.final.lower, hi + 1e-9);
      EXPECT_GE(r.final.upper, lo - 1e-9);
      EXPECT_NEAR(r.final.lower, vh, hi - lo + 1e-4);
    }
}

// The bounds at b0 as the threads report them: never loosening, never crossing, and within
// the exact value's bracket at every report.
TEST(HsviThreads, TheBoundsAreValidAtEveryInstant) {
  const Pomdp m = random_pomdp(11, 8, 2, 2, 0.9);
  const int H = 10;
  const auto [vh, lo, hi] = exact_bracket(m, H);
  std::vector<SolverProgress> seen;
  SolverOptions o = threaded(20'000, 1e-7);
  o.progress_interval_s = 0;
  o.progress = [&](const SolverProgress& p) { seen.push_back(p); };
  solve_hsvi(m, o);
  ASSERT_GT(seen.size(), 10u);
  for (std::size_t i = 0; i < seen.size(); ++i) {
    EXPECT_LE(seen[i].lower, hi + 1e-9);
    EXPECT_GE(seen[i].upper, lo - 1e-9);
    EXPECT_LE(seen[i].lower, seen[i].upper);
    if (i == 0) continue;
    EXPECT_GE(seen[i].lower, seen[i - 1].lower);
    EXPECT_LE(seen[i].upper, seen[i - 1].upper);
    EXPECT_GE(seen[i].backups, seen[i - 1].backups);
  }
}

// Acting by a closed policy the threads built earns at least its lower bound.
TEST(HsviThreads, ASimulatedClosedPolicyLiesBetweenTheBounds) {
  ASPECTLAB_NEEDS_POMDP_BENCHMARKS();
  for (const char* name : {"cassandra_tiger.95.POMDP", "cassandra_shuttle.95.POMDP", "cassandra_4x3.95.POMDP",
                           "RockSample_4_4.pomdp", "nova_tiger_grid.pomdp", "sarsop_Hallway.pomdp"}) {
    SCOPED_TRACE(name);
    const Pomdp m = load_pomdp(testing::pomdp_benchmarks() / name);
    SolverOptions o = threaded(500, 1e-3);
    o.closed_policy = true;
    const SolveResult r = solve_hsvi(m, o);
    if (r.status == SolveStatus::BudgetSpent) EXPECT_GE(r.final.backups, 500);  // the last trial backs up past it
    const Evaluation e = evaluate_policy(m, r.policy, 2000, 7);
    EXPECT_GE(e.mean_reward + e.ci95, r.final.lower) << "mean " << e.mean_reward << " ± " << e.ci95;
    EXPECT_LE(e.mean_reward - e.ci95, r.final.upper) << "mean " << e.mean_reward << " ± " << e.ci95;
  }
}

// A budget of backups gives the same solve on every run, whatever the threads' timing: the
// same bounds and the same vectors, on the models the lab and the benchmarks solve.
TEST(HsviThreads, TwoThreadsGiveTheSameSolveOnEveryRun) {
  ASPECTLAB_NEEDS_POMDP_BENCHMARKS();
  for (const char* name : {"RockSample_4_4.pomdp", "nova_tiger_grid.pomdp"})
    for (const char* algorithm : {"hsvi2-mixed", "hsvi2-sampled"}) {
      SCOPED_TRACE(::testing::Message() << name << ", " << algorithm);
      const Pomdp m = load_pomdp(testing::pomdp_benchmarks() / name);
      SolverOptions o = threaded(1'500, 1e-6);
      set_algorithm(o, algorithm);
      const SolveResult first = solve_hsvi(m, o), second = solve_hsvi(m, o);
      EXPECT_EQ(first.final.lower, second.final.lower);
      EXPECT_EQ(first.final.upper, second.final.upper);
      EXPECT_EQ(first.final.trials, second.final.trials);
      EXPECT_EQ(first.policy.alpha, second.policy.alpha);
      EXPECT_EQ(first.policy.action, second.policy.action);
    }
}

// The members only peek through the bounds' readers and the calling thread files what they
// found in a fixed order, so the thread count changes how fast a budget is spent, not what it buys.
TEST(HsviThreads, OneTwoAndThreeThreadsGiveTheSameSolve) {
  ASPECTLAB_NEEDS_POMDP_BENCHMARKS();
  for (const char* name : {"RockSample_4_4.pomdp", "nova_tiger_grid.pomdp", "sarsop_Hallway2.pomdp"}) {
    SCOPED_TRACE(name);
    const Pomdp m = load_pomdp(testing::pomdp_benchmarks() / name);
    const SolveResult one = solve_hsvi(m, threaded(1'000, 1e-6, 1));
    for (const int threads : {2, 3}) {
      SCOPED_TRACE(::testing::Message() << threads << " threads");
      const SolveResult many = solve_hsvi(m, threaded(1'000, 1e-6, threads));
      EXPECT_EQ(one.final.lower, many.final.lower);
      EXPECT_EQ(one.final.upper, many.final.upper);
      EXPECT_EQ(one.final.trials, many.final.trials);
      EXPECT_EQ(one.policy.alpha, many.policy.alpha);
      EXPECT_EQ(one.policy.action, many.policy.action);
    }
  }
}

// A trial's levels keep their successors for the backups while they fit in kept_successors_mb;
// past it the backups compute them again. Either way the beliefs, and so the solve, are the same.
TEST(HsviThreads, BackupsThatComputeTheSuccessorsAgainGiveTheSameSolve) {
  ASPECTLAB_NEEDS_POMDP_BENCHMARKS();
  for (const char* name : {"RockSample_4_4.pomdp", "nova_tiger_grid.pomdp"}) {
    const Pomdp m = load_pomdp(testing::pomdp_benchmarks() / name);
    for (const int threads : {1, 2}) {
      SCOPED_TRACE(::testing::Message() << name << ", " << threads << " threads");
      const SolveResult kept = solve_hsvi(m, threaded(1'000, 1e-6, threads));
      for (const double mb : {0.0, 0.01}) {  // none kept; the first levels only
        SolverOptions o = threaded(1'000, 1e-6, threads);
        o.kept_successors_mb = mb;
        const SolveResult again = solve_hsvi(m, o);
        EXPECT_EQ(kept.final.lower, again.final.lower);
        EXPECT_EQ(kept.final.upper, again.final.upper);
        EXPECT_EQ(kept.final.trials, again.final.trials);
        EXPECT_EQ(kept.policy.alpha, again.policy.alpha);
      }
    }
  }
}

// Memory pressure makes the solver prune and drop vectors between the threads' shares: still valid.
TEST(HsviThreads, PruningUnderAMemoryBudgetKeepsTheBoundsValid) {
  ASPECTLAB_NEEDS_POMDP_BENCHMARKS();
  const Pomdp m = load_pomdp(testing::pomdp_benchmarks() / "RockSample_4_4.pomdp");
  SolverOptions o = threaded(4'000, 1e-3);
  o.memory_mb = 0.5;
  o.closed_policy = true;
  const SolveResult r = solve_hsvi(m, o);
  // Its lower bound lies within a few hundredths of what the policy earns: enough runs to tell.
  const Evaluation e = evaluate_policy(m, r.policy, 20000, 3);
  EXPECT_GE(e.mean_reward + e.ci95, r.final.lower);
  EXPECT_LE(e.mean_reward - e.ci95, r.final.upper);
  EXPECT_LE(r.final.lower, r.final.upper);
}

}  // namespace
}  // namespace aspectlab::pomdp
