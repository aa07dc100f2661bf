#include "core/pomdp/hsvi.hpp"

#include <filesystem>
#include <random>
#include <thread>

#include <gtest/gtest.h>

#include "../../support/pomdp_files.hpp"
#include "../../support/random_pomdp.hpp"
#include "core/pomdp/belief_update.hpp"
#include "core/pomdp/bounds.hpp"
#include "core/pomdp/evaluate.hpp"
#include "core/pomdp/pomdp_format.hpp"
#include "core/util/team.hpp"

namespace aspectlab::pomdp {
namespace {

namespace fs = std::filesystem;

fs::path benchmarks() { return testing::pomdp_benchmarks(); }

Pomdp tiger() { return parse_pomdp(testing::kTigerPomdp, "tiger.pomdp"); }

// Solves bounded by backups, never by time: the same result on any machine at any load.
SolverOptions quick(std::int64_t backups, double precision = 1e-3) {
  SolverOptions o;
  o.stop = Termination::work(backups);
  o.precision = precision;
  return o;
}

TEST(Hsvi, BracketsTheExactValueOfTiger) {
  const SolveResult r = solve_hsvi(tiger(), quick(200'000));
  EXPECT_EQ(r.status, SolveStatus::Converged);
  EXPECT_LE(r.final.upper - r.final.lower, 1e-3);
  // V*(b0) = 19.3716 ± 0.0005 (SARSOP's and ZMDP's converged bounds agree on [19.3711, 19.3721]).
  EXPECT_LE(r.final.lower, 19.3721 + 1e-6);
  EXPECT_GE(r.final.upper, 19.3711 - 1e-6);
}

// A backed-up value at a corner (a belief certain of one state) lowers that corner itself, so
// every belief near it gains, and the points the lower corner now implies are dropped.
TEST(UpperBound, ACornerValueLowersTheCornerAndDropsWhatItImplies) {
  const Pomdp m = tiger();
  UpperBound hi;
  hi.init_fib(m);
  const Eigen::VectorXd fib = hi.corners();
  SparseVector half;
  half.index = {0, 1};
  half.value = {0.5, 0.5};
  SparseVector near0;
  near0.index = {0, 1};
  near0.value = {0.9, 0.1};
  const double at_half = 0.5 * (fib[0] + fib[1]) - 1.0;
  hi.add(half, at_half);  // a point just under the corners' line
  ASSERT_EQ(hi.size(), 1u);
  const double before = hi.value(near0);
  SparseVector corner0;
  corner0.index = {0};
  corner0.value = {1.0};
  hi.add(corner0, fib[0] - 3.0);
  EXPECT_DOUBLE_EQ(hi.corners()[0], fib[0] - 3.0);
  EXPECT_LT(hi.value(near0), before - 2.0);  // 0.9 of the corner's 3 less
  EXPECT_LE(hi.value(half), at_half);        // and the bound there did not loosen
  hi.prune();
  EXPECT_EQ(hi.size(), 0u);  // the lower corner implies the point at (0.5, 0.5): the prune drops it
  EXPECT_LE(hi.value(half), at_half);
}

TEST(Hsvi, ConvergesOnPaintWithFewUpperPointsOnceCornersAreBackedUp) {
  ASPECTLAB_NEEDS_POMDP_BENCHMARKS();
  // Before corners were backed up, paint took 0.51 s here and nearly 1,700 upper points; with
  // them (hsvi2-mixed and hsvi2-gap), 0.01 s and 25. The point count says it without timing.
  SolverOptions o = quick(200'000);
  set_algorithm(o, "hsvi2-mixed");
  ASSERT_TRUE(o.corner_sweeps);
  const SolveResult r = solve_hsvi(load_pomdp(benchmarks() / "nova_paint_95.pomdp"), o);
  EXPECT_EQ(r.status, SolveStatus::Converged);
  EXPECT_LT(r.final.upper_points, 200u);
  set_algorithm(o, "hsvi2");  // as Smith & Simmons: no corner sweeps
  EXPECT_FALSE(o.corner_sweeps);
}

TEST(Hsvi, BoundsNeverLoosenOverTime) {
  ASPECTLAB_NEEDS_POMDP_BENCHMARKS();
  std::vector<SolverProgress> seen;
  SolverOptions o = quick(5'000, 1e-6);
  o.progress_interval_s = 0;
  o.progress = [&](const SolverProgress& p) { seen.push_back(p); };
  solve_hsvi(load_pomdp(benchmarks() / "cassandra_4x3.95.POMDP"), o);
  ASSERT_GT(seen.size(), 10u);
  for (std::size_t i = 1; i < seen.size(); ++i) {
    EXPECT_GE(seen[i].lower, seen[i - 1].lower);
    EXPECT_LE(seen[i].upper, seen[i - 1].upper);
    EXPECT_LE(seen[i].lower, seen[i].upper);
  }
}

// A belief over about half of the states, drawn at random (state 0 alone if none is drawn).
SparseVector random_sparse_belief(std::mt19937_64& rng, int num_states) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  SparseVector b;
  double sum = 0;
  for (int s = 0; s < num_states; ++s)
    if (unit(rng) < 0.5) {
      b.index.push_back(s);
      b.value.push_back(unit(rng) + 0.05);
      sum += b.value.back();
    }
  if (b.index.empty()) return SparseVector{{0}, {1.0}};
  for (double& v : b.value) v /= sum;
  return b;
}

// The upper bound keeps the values of beliefs met before and tries only the points changed
// since; asked at the same beliefs after the same changes, it must give what a bound that
// never met them gives (the full sawtooth), corners lowered on the way included.
TEST(UpperBound, AValueMetBeforeIsTheFullSawtoothAfterLaterChanges) {
  const Pomdp m = random_pomdp(7, 12, 2, 2, 0.9);
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  auto random_belief = [&] { return random_sparse_belief(rng, m.num_states); };
  std::vector<SparseVector> queries;
  for (int i = 0; i < 40; ++i) queries.push_back(random_belief());
  UpperBound met, fresh;
  met.init_fib(m);
  fresh.init_fib(m);
  for (int step = 0; step < 300; ++step) {
    SparseVector b = random_belief();
    if (step % 25 == 0) b = SparseVector{{int(rng() % 12)}, {1.0}};
    const double v = b.dot(met.corners()) - 0.5 * unit(rng);
    met.add(b, v);
    fresh.add(b, v);
    for (int k = 0; k < 3; ++k) met.value(queries[rng() % queries.size()]);
  }
  for (const SparseVector& q : queries) EXPECT_NEAR(met.value(q), fresh.value(q), 1e-12);
}

// A prune shared by a team (the members first sort out the points the others cannot imply)
// keeps the same points as one on the calling thread alone: the bound says the same everywhere.
TEST(UpperBound, APruneWithATeamKeepsThePointsOfOneWithout) {
  const Pomdp m = random_pomdp(9, 12, 2, 2, 0.9);
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  UpperBound alone, shared;
  alone.init_fib(m);
  shared.init_fib(m);
  std::vector<SparseVector> queries;
  for (int step = 0; step < 400; ++step) {
    const SparseVector b = random_sparse_belief(rng, m.num_states);
    // Some points well below the corners, some barely: the later ones imply many earlier ones.
    const double v = b.dot(alone.corners()) - (step % 3 == 0 ? 0.05 : 0.6) * unit(rng);
    alone.add(b, v);
    shared.add(b, v);
    if (step % 10 == 0) queries.push_back(b);
  }
  const std::size_t before = alone.size();
  Team team(2);
  alone.prune();
  shared.prune(&team);
  ASSERT_LT(alone.size(), before) << "the case should drop some points";
  EXPECT_EQ(shared.size(), alone.size());
  for (const SparseVector& q : queries) EXPECT_EQ(shared.value(q), alone.value(q));
}

// The MDP bound's and FIB's fixed points, by the textbook iteration (Jacobi, from R_max / (1-γ)),
// to check the faster route of mdp_upper_bound and UpperBound::init_fib (in place, FIB started
// from the MDP bound) against.
Eigen::MatrixXd q_by_the_book(const Pomdp& m, bool informed) {
  const int S = m.num_states, A = m.num_actions, O = m.num_observations;
  Eigen::MatrixXd Q = Eigen::MatrixXd::Constant(S, A, m.R.maxCoeff() / (1 - m.discount));
  for (int it = 0; it < 5000; ++it) {
    Eigen::MatrixXd next(S, A);
    for (int s = 0; s < S; ++s)
      for (int a = 0; a < A; ++a) {
        double future = 0;
        if (informed) {
          for (int o = 0; o < O; ++o) {
            double best = -1e300;
            for (int ap = 0; ap < A; ++ap) {
              double v = 0;
              for (int sp = 0; sp < S; ++sp)
                v += m.T[std::size_t(a)].at(s, sp) * m.Z[std::size_t(a)].at(sp, o) * Q(sp, ap);
              best = std::max(best, v);
            }
            future += best;
          }
        } else {
          for (int sp = 0; sp < S; ++sp) future += m.T[std::size_t(a)].at(s, sp) * Q.row(sp).maxCoeff();
        }
        next(s, a) = m.R(s, a) + m.discount * future;
      }
    Q = next;
  }
  return Q;
}

TEST(UpperBound, StartsFromTheMdpBoundAndEndsAtTheFastInformedBound) {
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    SCOPED_TRACE(seed);
    const Pomdp m = random_pomdp(seed, 6, 3, 2, 0.95);
    const Eigen::MatrixXd mdp = q_by_the_book(m, false), fib = q_by_the_book(m, true);
    const QTable start = mdp_upper_bound(m);
    UpperBound converged, stopped;
    converged.init_fib(m);
    stopped.init_fib(m, Termination::seconds(0));  // one FIB sweep from R_max / (1-γ), no MDP bound first
    for (int s = 0; s < m.num_states; ++s) {
      for (int a = 0; a < m.num_actions; ++a) {
        EXPECT_NEAR(start(s, a), mdp(s, a), 1e-6 * (1 + std::abs(mdp(s, a))));
        EXPECT_GE(start(s, a), fib(s, a) - 1e-9);  // so FIB may start there
      }
      const double corner = fib.row(s).maxCoeff();
      EXPECT_NEAR(converged.corners()[s], corner, 1e-6 * (1 + std::abs(corner)));
      EXPECT_GE(stopped.corners()[s], corner - 1e-9);
      EXPECT_GT(stopped.corners()[s], converged.corners()[s] + 1e-3);  // it really stopped early
    }
    EXPECT_GT((start - fib).maxCoeff(), 1e-3);  // the MDP bound is the looser of the two here
  }
}

// The lower bound keeps the best vector at beliefs met before and tries only vectors added
// since; after adds, prunes and drops of the oldest it must still give the first maximum
// over the vectors it holds, as a policy that never met the beliefs would.
TEST(LowerBound, ABestMetBeforeIsTheFirstMaximumAfterAddsPrunesAndDrops) {
  const int S = 9;
  const Pomdp m = random_pomdp(5, S, 3, 2, 0.9);
  std::mt19937_64 rng(13);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::vector<SparseVector> queries;
  for (int i = 0; i < 30; ++i) queries.push_back(random_sparse_belief(rng, S));
  LowerBound lower;
  lower.init_blind(m);
  auto expect_first_maximum = [&](const char* after) {
    SCOPED_TRACE(after);
    for (const SparseVector& q : queries) {
      std::size_t first = 0;
      for (std::size_t i = 1; i < lower.size(); ++i)
        if (q.dot(lower.alpha(i)) > q.dot(lower.alpha(first))) first = i;
      EXPECT_EQ(lower.best(q), first);
      EXPECT_EQ(lower.value(q), q.dot(lower.alpha(first)));
    }
  };
  for (int step = 1; step <= 200; ++step) {
    const SparseVector witness = random_sparse_belief(rng, S);
    Eigen::VectorXd alpha(S);
    for (int s = 0; s < S; ++s) alpha[s] = -5.0 + 0.05 * step + unit(rng);
    lower.add(to_alpha(alpha), step % 3, witness);
    for (int k = 0; k < 3; ++k) lower.value(queries[rng() % queries.size()]);
    if (step % 40 == 0) {
      expect_first_maximum("adds");
      lower.prune(queries[0]);
      expect_first_maximum("a prune");
    }
    if (step % 70 == 0) {
      lower.drop_oldest(lower.size() / 2, queries[1]);
      expect_first_maximum("a drop of the oldest");
    }
  }
  EXPECT_GT(lower.size(), 3u);
}

// A read split into parts (LowerBound::peek_part, for several threads) joins, in either order,
// to the whole read: the same vector, the first of equal maxima (the values here are whole
// numbers, so ties are common), whether the reader remembers the belief or not.
TEST(LowerBound, TheJoinedPartsOfAReadAreTheWholeRead) {
  const int S = 7;
  const Pomdp m = random_pomdp(3, S, 2, 2, 0.9);
  std::mt19937_64 rng(5);
  std::uniform_int_distribution<int> whole(-3, 3);
  std::vector<SparseVector> queries;
  for (int i = 0; i < 40; ++i) queries.push_back(random_sparse_belief(rng, S));
  for (int s = 0; s < S; ++s) queries.push_back(SparseVector{{s}, {1.0}});  // corners: whole values
  LowerBound lower;
  lower.init_blind(m);
  LowerBound::Reader reader;
  std::size_t ties = 0;
  for (int step = 1; step <= 60; ++step) {
    Eigen::VectorXd alpha(S);
    for (int s = 0; s < S; ++s) alpha[s] = double(whole(rng));
    lower.add(to_alpha(alpha), step % 2, queries[rng() % queries.size()]);
    if (step % 20 == 0) lower.prune(queries[0]);
    for (const SparseVector& q : queries) {
      const std::uint64_t key = belief_hash(q);
      const LowerBound::Found whole_read = lower.peek(q, key, reader);
      for (const std::size_t parts : {2u, 3u}) {
        LowerBound::Found forward = lower.peek_part(q, key, reader, 0, parts),
                          backward = lower.peek_part(q, key, reader, parts - 1, parts);
        for (std::size_t p = 1; p < parts; ++p) {
          forward = LowerBound::joined(forward, lower.peek_part(q, key, reader, p, parts));
          backward = LowerBound::joined(backward, lower.peek_part(q, key, reader, parts - 1 - p, parts));
        }
        EXPECT_EQ(forward.index(), whole_read.index()) << "step " << step << ", " << parts << " parts";
        EXPECT_EQ(backward.index(), whole_read.index()) << "step " << step << ", " << parts << " parts";
        EXPECT_EQ(forward.value(), whole_read.value());
      }
      for (std::size_t i = whole_read.index() + 1; i < lower.size(); ++i)
        ties += q.dot(lower.alpha(i)) == whole_read.value();
      if (rng() % 2) lower.remember(reader, whole_read);  // some met before, some not
    }
  }
  EXPECT_GT(ties, 0u) << "no equal maxima met: the test says nothing about them";
}

TEST(Hsvi, BracketsExactValuesOfSmallRandomPomdps) {
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    SCOPED_TRACE(seed);
    const Pomdp m = random_pomdp(seed, 3, 2, 2, 0.5);
    const int H = 10;
    // V* lies within the horizon-H value plus what the remaining steps can add or take.
    const auto [vh, lo, hi] = exact_bracket(m, H);
    const SolveResult r = solve_hsvi(m, quick(200'000, 1e-5));
    EXPECT_EQ(r.status, SolveStatus::Converged);
    EXPECT_LE(r.final.lower, hi + 1e-9);
    EXPECT_GE(r.final.upper, lo - 1e-9);
    EXPECT_NEAR(r.final.lower, vh, hi - lo + 1e-4);  // and it converged to it
  }
}

// Backing vectors up over blocks (Pomdp::block_size, a MOMDP's fully observed part) is valid
// for any blocks: with blocks of 1, 2 and 3 states (3 does not divide 4: whole vectors) the
// bounds still bracket the exact value and converge to it.
TEST(Hsvi, BlockVectorsBracketExactValuesOfSmallRandomPomdps) {
  for (std::uint64_t seed = 1; seed <= 4; ++seed)
    for (const int block : {1, 2, 3}) {
      SCOPED_TRACE(::testing::Message() << "seed " << seed << ", blocks of " << block);
      Pomdp m = random_pomdp(seed, 4, 2, 2, 0.5);
      const int H = 10;
      const auto [vh, lo, hi] = exact_bracket(m, H);
      m.block_size = block;
      SolverOptions o = quick(200'000, 1e-5);
      o.blocks = true;
      const SolveResult r = solve_hsvi(m, o);
      EXPECT_EQ(r.status, SolveStatus::Converged);
      EXPECT_LE(r.final.lower, hi + 1e-9);
      EXPECT_GE(r.final.upper, lo - 1e-9);
      EXPECT_NEAR(r.final.lower, vh, hi - lo + 1e-4);
      if (block < 3)
        for (std::size_t i = m.num_actions; i < r.policy.size(); ++i)
          EXPECT_FALSE(r.policy.alpha[i].dense()) << "a backed-up vector covers its blocks only";
    }
}

// Merging the least likely observations (SolverOptions::merged_observation_mass, here far more
// than the lab merges) keeps both bounds on V*: they still bracket the exact value, and acting by
// the closed policy earns its lower bound.
TEST(Hsvi, MergedObservationsStillBracketExactValuesOfSmallRandomPomdps) {
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    SCOPED_TRACE(seed);
    const Pomdp m = random_pomdp(seed, 4, 2, 6, 0.5);
    const auto [vh, lo, hi] = exact_bracket(m, 6);  // (2 actions x 6 observations)^6 leaves
    SolverOptions o = quick(20'000, 1e-5);
    o.merged_observation_mass = 0.3;
    o.closed_policy = true;
    const SolveResult r = solve_hsvi(m, o);
    EXPECT_LE(r.final.lower, hi + 1e-9);
    EXPECT_GE(r.final.upper, lo - 1e-9);
    EXPECT_LE(r.final.upper - r.final.lower, 0.3 * (m.R.maxCoeff() - m.R.minCoeff()) / (1 - m.discount))
        << "what merging gives up is at most its share of the gap";
    const Evaluation e = evaluate_policy(m, r.policy, 4000, 3);
    EXPECT_GE(e.mean_reward + e.ci95, r.final.lower) << "mean " << e.mean_reward << " ± " << e.ci95;
  }
}

// Tiger (open the door without the tiger: +1, with it: -10; listening costs 0.1) whose listening
// mostly hears a hint (0.6 against 0.35) and rarely (0.05) hears for certain: the rare hearings
// are merged, and their mixture knows nothing where each of them knows all. Only an upper value
// that bounds each merged belief (the corners'), not one of their mixture, stays above V*.
Pomdp tiger_with_rare_certain_hearings() {
  return parse_pomdp(R"(discount: 0.9
values: reward
states: tiger-left tiger-right
actions: listen open-left open-right
observations: hint-left hint-right certainly-left certainly-right
start: 0.5 0.5
T:listen
identity
T:open-left
uniform
T:open-right
uniform
O:listen
0.6 0.35 0.05 0
0.35 0.6 0 0.05
O:open-left
1 0 0 0
1 0 0 0
O:open-right
1 0 0 0
1 0 0 0
R:listen : * : * : * -0.1
R:open-left : tiger-left : * : * -10
R:open-left : tiger-right : * : * 1
R:open-right : tiger-left : * : * 1
R:open-right : tiger-right : * : * -10
)",
                     "tiger-rare-certain.pomdp");
}

TEST(Hsvi, MergedObservationsAreBoundedEachNotByTheirMixture) {
  const Pomdp m = tiger_with_rare_certain_hearings();
  const SolveResult exact = solve_hsvi(m, quick(200'000, 1e-5));
  ASSERT_EQ(exact.status, SolveStatus::Converged);
  SolverOptions o = quick(20'000, 1e-7);
  o.merged_observation_mass = 0.12;  // the two certain hearings, 0.05 in all, where a hint is 0.475
  o.closed_policy = true;
  const SolveResult merged = solve_hsvi(m, o);
  EXPECT_GE(merged.final.upper, exact.final.lower - 1e-9);
  EXPECT_LE(merged.final.lower, exact.final.upper + 1e-9);
  EXPECT_GT(merged.final.upper - merged.final.lower, 1e-4) << "the merged hearings' gap stays open";
}

TEST(Hsvi, RefusesADiscountOfOne) {
  Pomdp m = random_pomdp(1, 2, 2, 2, 1.0);
  try {
    solve_hsvi(m, quick(1'000));
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("needs a discount below 1"), std::string::npos);
  }
}

TEST(Hsvi, StopsWhenCancelled) {
  const Pomdp m = random_pomdp(3, 4, 3, 3, 0.99);
  CancelToken cancel;
  cancel.cancel();
  SolverOptions o = quick(100'000'000, 1e-9);
  o.stop = o.stop.with_cancel(cancel);
  const SolveResult r = solve_hsvi(m, o);
  EXPECT_EQ(r.status, SolveStatus::Cancelled);
  EXPECT_EQ(r.final.backups, 0);  // not one backup after the cancel, initialisation included
  EXPECT_GT(r.policy.size(), 0u);
}

// A work budget decides what a solve gives: two runs with the same budget agree on every bound
// and every vector of the policy, whatever else the machine does meanwhile (and whatever the
// progress callback costs).
class HsviVariant : public ::testing::TestWithParam<const char*> {};

// Each variant's bounds bracket the exact value of small random POMDPs and converge to it;
// hsvi2-sampled draws its observations, from a seeded generator.
TEST_P(HsviVariant, BracketsExactValuesOfSmallRandomPomdps) {
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    SCOPED_TRACE(seed);
    const Pomdp m = random_pomdp(seed, 4, 2, 2, 0.5);
    const int H = 10;
    const auto [vh, lo, hi] = exact_bracket(m, H);
    SolverOptions o = quick(200'000, 1e-5);
    set_algorithm(o, GetParam());
    const SolveResult r = solve_hsvi(m, o);
    EXPECT_EQ(r.status, SolveStatus::Converged);
    EXPECT_LE(r.final.lower, hi + 1e-9);
    EXPECT_GE(r.final.upper, lo - 1e-9);
    EXPECT_NEAR(r.final.lower, vh, hi - lo + 1e-4);
  }
}

TEST_P(HsviVariant, AWorkBudgetGivesTheSamePolicyEveryRun) {
  const Pomdp m = random_pomdp(5, 12, 3, 4, 0.95);
  SolverOptions o = quick(3'000, 1e-9);
  set_algorithm(o, GetParam());
  const SolveResult a = solve_hsvi(m, o);
  long reports = 0;
  o.progress_interval_s = 0;
  o.progress = [&](const SolverProgress&) {
    ++reports;
    volatile double x = 0;
    for (int i = 0; i < 20000; ++i) x = x + 1;  // a slow listener does not change the result
  };
  const SolveResult b = solve_hsvi(m, o);
  EXPECT_EQ(a.status, SolveStatus::BudgetSpent);
  EXPECT_EQ(reports, b.final.trials + 1);  // the slow listener heard every trial, and the end
  EXPECT_GT(reports, 5);
  EXPECT_EQ(a.final.backups, b.final.backups);
  EXPECT_EQ(a.final.lower, b.final.lower);
  EXPECT_EQ(a.final.upper, b.final.upper);
  ASSERT_EQ(a.policy.size(), b.policy.size());
  for (std::size_t i = 0; i < a.policy.size(); ++i) {
    EXPECT_EQ(a.policy.action[i], b.policy.action[i]);
    EXPECT_EQ(a.policy.alpha[i], b.policy.alpha[i]);
  }
  // and a larger budget is a different (tighter or equal) solve, so the budget is what was used
  SolverOptions more = quick(6'000, 1e-9);
  set_algorithm(more, GetParam());
  const SolveResult c = solve_hsvi(m, more);
  EXPECT_GT(c.final.backups, a.final.backups);
  EXPECT_LE(c.final.upper - c.final.lower, a.final.upper - a.final.lower);
}

INSTANTIATE_TEST_SUITE_P(Variants, HsviVariant, ::testing::Values("hsvi2", "hsvi2-gap", "hsvi2-mixed", "hsvi2-sampled"),
                         [](const auto& info) {
                           std::string n = info.param;
                           for (char& c : n)
                             if (c == '-') c = '_';
                           return n;
                         });

// A cancel raised from another thread while the solver works stops it within a backup or an
// initialisation sweep: well inside 100 ms on this small problem (the bound is generous; what is
// checked is that the cancel is heeded at all before the huge budget would end the solve).
TEST(Hsvi, ACancelFromAnotherThreadStopsTheSolve) {
  const Pomdp m = random_pomdp(3, 30, 4, 4, 0.999);
  CancelToken cancel;
  SolverOptions o = quick(1'000'000'000, 1e-12);
  o.stop = o.stop.with_cancel(cancel);
  std::atomic<long> backups{0};
  o.progress_interval_s = 0;
  o.progress = [&](const SolverProgress& p) { backups = p.backups; };
  std::thread solver([&] {
    const SolveResult r = solve_hsvi(m, o);
    EXPECT_EQ(r.status, SolveStatus::Cancelled);
  });
  while (backups.load() < 50) std::this_thread::yield();
  const auto t0 = std::chrono::steady_clock::now();
  cancel.cancel();
  solver.join();
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 2.0);
}

TEST(Policy, RoundTripsThroughJsonAndApplXml) {
  const SolveResult r = solve_hsvi(random_pomdp(2, 3, 2, 2, 0.9), quick(2'000));
  const Policy& p = r.policy;
  const Policy j = Policy::from_json(p.to_json());
  const Policy x = Policy::from_appl_xml(p.to_appl_xml());
  ASSERT_EQ(j.size(), p.size());
  ASSERT_EQ(x.size(), p.size());
  for (std::size_t i = 0; i < p.size(); ++i) {
    EXPECT_EQ(j.action[i], p.action[i]);
    EXPECT_EQ(x.action[i], p.action[i]);
    EXPECT_EQ(j.alpha[i], p.alpha[i]);  // single-precision entries read back exactly
    EXPECT_EQ(x.alpha[i], p.alpha[i]);
  }
  EXPECT_THROW(Policy::from_json({{"format", "nope"}}), std::invalid_argument);
  EXPECT_THROW(Policy::from_appl_xml("<Policy></Policy>"), std::invalid_argument);
}

// A policy of block vectors writes its blocks to JSON and APPL's MOMDP form (a vector per
// covered block, obsValue = the block) and reads back to the same values at every belief
// inside a block.
TEST(Policy, BlockVectorsRoundTripThroughJsonAndApplXml) {
  Pomdp m = random_pomdp(5, 6, 3, 2, 0.9);
  m.block_size = 2;
  SolverOptions o = quick(2'000);
  o.blocks = true;
  const Policy p = solve_hsvi(m, o).policy;
  const Policy j = Policy::from_json(p.to_json());
  ASSERT_EQ(j.size(), p.size());
  for (std::size_t i = 0; i < p.size(); ++i) EXPECT_EQ(j.alpha[i], p.alpha[i]);
  const std::string xml = p.to_appl_xml();
  EXPECT_NE(xml.find("vectorLength=\"2\" numObsValue=\"3\""), std::string::npos) << xml.substr(0, 400);
  const Policy x = Policy::from_appl_xml(xml);
  EXPECT_EQ(x.num_states, 6);
  std::mt19937_64 rng(3);
  for (int k = 0; k < 3; ++k)
    for (int trial = 0; trial < 20; ++trial) {
      SparseVector b;
      const double w = std::uniform_real_distribution<double>(0, 1)(rng);
      b.index = {2 * k, 2 * k + 1};
      b.value = {w, 1 - w};
      EXPECT_NEAR(x.value(b), p.value(b), 1e-6) << "block " << k;
    }
}

TEST(Policy, ReadsApplSparseVectors) {
  const std::string xml =
      "<Policy><AlphaVector vectorLength=\"3\" numObsValue=\"1\" numVectors=\"1\">"
      "<SparseVector action=\"2\" obsValue=\"0\"><Entry>1 4.5</Entry><Entry>2 -1</Entry></SparseVector>"
      "</AlphaVector></Policy>";
  const Policy p = Policy::from_appl_xml(xml);
  ASSERT_EQ(p.size(), 1u);
  EXPECT_EQ(p.action[0], 2);
  EXPECT_EQ(p.alpha[0].to_dense(), Eigen::Vector3f(0, 4.5f, -1));
}

TEST(Policy, StoredVectorsAreRoundedDownSoTheyStayLowerBounds) {
  Eigen::VectorXd v(3);
  v << 0.1, -1.0 / 3.0, 19.371057095548146;
  const AlphaVector a = to_alpha(v);
  for (int i = 0; i < 3; ++i) {
    EXPECT_LE(double(a[i]), v[i]);
    EXPECT_GT(double(a[i]), v[i] - 1e-5 * (1 + std::abs(v[i])));
  }
}

// On every shared file the tests solve, the simulated value of a closed policy lies between the
// bounds (within its confidence interval), long before the solve converges. (With witness-only
// pruning, RockSample[4,4] after 500 backups claimed 17.92 and its policy earned 7.7.)
TEST(Evaluate, SimulatedValueLiesBetweenTheBounds) {
  ASPECTLAB_NEEDS_POMDP_BENCHMARKS();
  for (const char* name : {"cassandra_tiger.95.POMDP", "cassandra_shuttle.95.POMDP", "cassandra_parr95.95.POMDP",
                           "cassandra_cheese.95.POMDP", "nova_paint_95.pomdp", "cassandra_4x3.95.POMDP",
                           "RockSample_4_4.pomdp", "nova_tiger_grid.pomdp", "sarsop_Hallway.pomdp"}) {
    SCOPED_TRACE(name);
    const Pomdp m = load_pomdp(benchmarks() / name);
    SolverOptions o = quick(500);
    o.closed_policy = true;  // so acting by the policy earns its lower bound at every instant
    const SolveResult r = solve_hsvi(m, o);
    const Evaluation e = evaluate_policy(m, r.policy, 2000, 7);
    EXPECT_GE(e.mean_reward + e.ci95, r.final.lower) << "mean " << e.mean_reward << " ± " << e.ci95;
    EXPECT_LE(e.mean_reward - e.ci95, r.final.upper) << "mean " << e.mean_reward << " ± " << e.ci95;
  }
}

}  // namespace
}  // namespace aspectlab::pomdp
