#include "core/plan/mi_planner.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "../../support/tiny_model.hpp"
#include "core/belief/bayes_filter.hpp"
#include "core/model/model_json.hpp"
#include "core/plan/random_planner.hpp"

namespace aspectlab {
namespace {

TEST(MiPlanner, ScoresEveryActionAndChoosesTheMostInformative) {
  const ObjectModel m = testing::probe_model();
  MiPlanner planner(m);
  Rng rng(1);
  const Decision d = planner.select(Belief::prior(m), rng);
  ASSERT_EQ(d.scores.size(), 3u);
  EXPECT_EQ(m.programs[d.action].name, "PROBE");
  EXPECT_GT(d.scores[1], 0.5);
  EXPECT_NEAR(d.scores[0], 0.0, 1e-12);  // LOOK: same in both aspects
  EXPECT_NEAR(d.scores[2], 0.0, 1e-12);  // WAVE: same in both aspects
}

TEST(MiPlanner, AnActionMaskRestrictsTheChoiceButEveryScoreIsReported) {
  const ObjectModel m = testing::probe_model();
  MiPlanner looking_only(m, InformationTarget::State, {true, false, true});
  Rng rng(1);
  for (int i = 0; i < 20; ++i) {
    const Decision d = looking_only.select(Belief::prior(m), rng);
    EXPECT_NE(m.programs[d.action].name, "PROBE");
    ASSERT_EQ(d.scores.size(), 3u);
    EXPECT_GT(d.scores[1], 0.5);  // still scored: the trace shows what touching would have told
  }
  EXPECT_THROW(MiPlanner(m, InformationTarget::State, {false, false, false}), std::invalid_argument);
  EXPECT_THROW(MiPlanner(m, InformationTarget::State, {true}), std::invalid_argument);
}

TEST(MiPlanner, ScoresUseTheBeliefPredictedThroughTheAction) {
  // In the tiny model PUSH moves A from x0 to x1; MI must be computed after that move.
  const ObjectModel m = testing::tiny_model();
  MiPlanner planner(m);
  Belief b = Belief::prior(m);
  const auto s = planner.scores(b);
  const double direct = mutual_information(OutcomeTable(m, 1), predict(m, b, 1), InformationTarget::State);
  EXPECT_DOUBLE_EQ(s[1], direct);
  const double unpredicted = mutual_information(OutcomeTable(m, 1), b, InformationTarget::State);
  EXPECT_GT(std::abs(s[1] - unpredicted), 1e-3);
}

TEST(MiPlanner, BreaksTiesWithTheSeededGenerator) {
  const ObjectModel m = testing::probe_model();
  Eigen::MatrixXd known(2, 2);
  known << 1, 0, 0, 0;  // nothing left to learn: every action ties at 0
  MiPlanner planner(m);
  std::vector<std::size_t> first, again;
  Rng r1(42), r2(42);
  for (int i = 0; i < 20; ++i) first.push_back(planner.select(Belief(known), r1).action);
  for (int i = 0; i < 20; ++i) again.push_back(planner.select(Belief(known), r2).action);
  EXPECT_EQ(first, again);
  EXPECT_GT(std::set<std::size_t>(first.begin(), first.end()).size(), 1u);
}

// A box with a lid, by hand: LOOK tells A from B only once the box is open, and OPEN shows
// nothing itself (its own reading is + for both). From the closed box every one-step score is
// 0 bits, so the dissertation's one-step planner can only guess; two steps ahead, OPEN is worth
// exactly 1 bit (0 now, then LOOK's 1 bit: openA reads LOOK + surely, openB surely -), LOOK and
// WAIT 0 (after them the box is still closed, and one step of OPEN tells nothing).
ObjectModel box_with_lid() {
  return model_from_json(nlohmann::json::parse(R"({
    "format": "aspectlab.model/1",
    "name": "box-with-lid",
    "programs": [{"name": "LOOK", "kind": "manual"}, {"name": "OPEN", "kind": "manual"},
                 {"name": "WAIT", "kind": "manual"}],
    "aspects": [
      {"name": "closed", "p_plus": {"LOOK": 0.5, "OPEN": 0.5, "WAIT": 0.5}},
      {"name": "openA", "p_plus": {"LOOK": 1.0, "OPEN": 1.0, "WAIT": 0.5}},
      {"name": "openB", "p_plus": {"LOOK": 0.0, "OPEN": 1.0, "WAIT": 0.5}}
    ],
    "objects": [
      {"name": "A", "prior": {"closed": 1.0}, "transitions": {"OPEN": {"closed": {"openA": 1.0}}}},
      {"name": "B", "prior": {"closed": 1.0}, "transitions": {"OPEN": {"closed": {"openB": 1.0}}}}
    ]
  })"),
                         "box-with-lid");
}

TEST(MiPlanner, LooksFurtherWhenOneStepTellsNothing) {
  const ObjectModel m = box_with_lid();
  const Belief b = Belief::prior(m);
  const std::size_t look = *m.find_program("LOOK"), open = *m.find_program("OPEN"), wait = *m.find_program("WAIT");
  Rng rng(1);
  MiPlanner greedy(m, InformationTarget::State, {}, MiLookahead::one_step());
  const Decision g = greedy.select(b, rng);
  EXPECT_EQ(greedy.name(), "mi-greedy");
  for (double s : g.scores) EXPECT_NEAR(s, 0.0, 1e-12);  // one step: nothing to choose by
  EXPECT_EQ(greedy.last_depth(), 1);

  MiPlanner planner(m);
  const Decision d = planner.select(b, rng);
  EXPECT_EQ(planner.last_depth(), 2);
  EXPECT_EQ(d.action, open);
  EXPECT_NEAR(d.scores[open], 1.0, 1e-12);
  EXPECT_NEAR(d.scores[look], 0.0, 1e-12);
  EXPECT_NEAR(d.scores[wait], 0.0, 1e-12);
  // Three ahead: OPEN then LOOK still 1 bit (nothing is left to learn after); LOOK first now
  // reaches OPEN and LOOK within its three: 1 bit too; WAIT as well. Depth 2 is where they part.
  const std::vector<double> three = planner.lookahead_scores(b, 3);
  EXPECT_NEAR(three[open], 1.0, 1e-12);
  EXPECT_NEAR(three[look], 1.0, 1e-12);
  EXPECT_NEAR(three[wait], 1.0, 1e-12);
  // Once the box is open, one step (LOOK) decides: no lookahead.
  BayesFilter f(m);
  f.predict(open);
  EXPECT_EQ(planner.select(f.belief(), rng).action, look);
  EXPECT_EQ(planner.last_depth(), 1);
}

// Once the lid is open, LOOK tells the full bit now, while WAIT and OPEN tell nothing now and
// leave LOOK's bit for the next action. Two actions ahead, undiscounted, the three tie at 1 bit
// and the planner may wait; with γ = 0.9 by hand: LOOK 1 + 0.9·0 = 1, WAIT and OPEN 0 + 0.9·1.
TEST(MiPlanner, ADiscountTakesTheInformationSooner) {
  const ObjectModel m = box_with_lid();
  const std::size_t look = *m.find_program("LOOK"), open = *m.find_program("OPEN"), wait = *m.find_program("WAIT");
  BayesFilter f(m);
  f.predict(open);
  const MiPlanner undiscounted(m, InformationTarget::Object, {}, {2, 3, 1.0});
  const std::vector<double> flat = undiscounted.lookahead_scores(f.belief(), 2);
  EXPECT_NEAR(flat[look], 1.0, 1e-12);
  EXPECT_NEAR(flat[wait], 1.0, 1e-12);
  EXPECT_NEAR(flat[open], 1.0, 1e-12);
  MiPlanner discounted(m, InformationTarget::Object, {}, {2, 3, 0.9});
  const std::vector<double> sooner = discounted.lookahead_scores(f.belief(), 2);
  EXPECT_NEAR(sooner[look], 1.0, 1e-12);
  EXPECT_NEAR(sooner[wait], 0.9, 1e-12);
  EXPECT_NEAR(sooner[open], 0.9, 1e-12);
  Rng rng(5);
  for (int i = 0; i < 10; ++i) EXPECT_EQ(discounted.select(f.belief(), rng).action, look);
  EXPECT_THROW(MiPlanner(m, InformationTarget::Object, {}, {2, 3, 0.0}), std::invalid_argument);
  EXPECT_THROW(MiPlanner(m, InformationTarget::Object, {}, {2, 3, 0.9, 1.0}), std::invalid_argument);  // drops all
}

// Leaving out the least likely outcomes, together at most a share ε, can only lower V_2, and by
// at most ε times the most a further action can tell (1 bit between two objects).
TEST(MiPlanner, LeavingOutUnlikelyOutcomesLowersTheValueByAtMostTheirShare) {
  const ObjectModel m = testing::tiny_model();
  Rng rng(11);
  int lowered = 0;
  for (double share : {0.05, 0.3}) {
    const MiPlanner exact(m, InformationTarget::Object, {}, {2, 2, 1.0});
    const MiPlanner pruned(m, InformationTarget::Object, {}, {2, 2, 1.0, share});
    for (int trial = 0; trial < 50; ++trial) {
      Eigen::MatrixXd p = Eigen::MatrixXd::NullaryExpr(
          m.num_objects(), m.num_aspects(), [&] { return std::uniform_real_distribution<double>(0.01, 1.0)(rng); });
      const Belief b(p / p.sum());
      const std::vector<double> v = exact.lookahead_scores(b, 2), w = pruned.lookahead_scores(b, 2);
      for (std::size_t a = 0; a < v.size(); ++a) {
        EXPECT_LE(w[a], v[a] + 1e-12);
        EXPECT_GE(w[a], v[a] - share * 1.0 - 1e-12);
        lowered += w[a] < v[a] - 1e-9;
      }
    }
  }
  EXPECT_GT(lowered, 0);  // some outcome was left out
}

TEST(RandomPlanner, DrawsEveryActionAndReportsNoScores) {
  RandomPlanner p(4);
  Rng rng(3);
  std::set<std::size_t> seen;
  for (int i = 0; i < 200; ++i) {
    const Decision d = p.select(Belief(), rng);
    ASSERT_LT(d.action, 4u);
    ASSERT_TRUE(std::isnan(d.scores[0]));
    seen.insert(d.action);
  }
  EXPECT_EQ(seen.size(), 4u);
}

// Fig. 4.6 in miniature: the box starts out of reach; PULL tells nothing itself, but brings it
// where ROTATE shows the discriminating face; PEEK tells a little at once (0.55 against 0.45).
ObjectModel out_of_reach() {
  return model_from_json(nlohmann::json::parse(R"({
    "format": "aspectlab.model/1", "name": "out-of-reach",
    "programs": [{"name": "LOOK", "kind": "visual"}, {"name": "PULL", "kind": "manual"},
                 {"name": "ROTATE", "kind": "manual"}, {"name": "PEEK", "kind": "manual"}],
    "aspects": [
      {"name": "far1", "p_plus": {"LOOK": 0.5, "PULL": 0.5, "ROTATE": 0.05, "PEEK": 0.55}},
      {"name": "far2", "p_plus": {"LOOK": 0.5, "PULL": 0.5, "ROTATE": 0.05, "PEEK": 0.45}},
      {"name": "near1", "p_plus": {"LOOK": 0.5, "PULL": 0.95, "ROTATE": 0.5, "PEEK": 0.5}},
      {"name": "near2", "p_plus": {"LOOK": 0.5, "PULL": 0.95, "ROTATE": 0.5, "PEEK": 0.5}},
      {"name": "face1", "p_plus": {"LOOK": 0.99, "PULL": 0.5, "ROTATE": 0.95, "PEEK": 0.5}},
      {"name": "face2", "p_plus": {"LOOK": 0.01, "PULL": 0.5, "ROTATE": 0.95, "PEEK": 0.5}}],
    "objects": [
      {"name": "one", "prior": {"far1": 1},
       "transitions": {"PULL": {"far1": {"near1": 1}}, "ROTATE": {"near1": {"face1": 1}}}},
      {"name": "two", "prior": {"far2": 1},
       "transitions": {"PULL": {"far2": {"near2": 1}}, "ROTATE": {"near2": {"face2": 1}}}}]
  })"),
                         "out-of-reach");
}

TEST(MiPlanner, AHorizonOfTwoSeesWhatAnActionMakesPossible) {
  const ObjectModel m = out_of_reach();
  const std::size_t pull = *m.find_program("PULL"), peek = *m.find_program("PEEK");
  const Belief b = Belief::prior(m);
  Rng rng(1);
  MiPlanner one_step(m, InformationTarget::Object, {}, MiLookahead::one_step());
  const Decision g = one_step.select(b, rng);
  EXPECT_EQ(g.action, peek);  // the little it tells at once beats nothing
  EXPECT_NEAR(g.scores[pull], 0.0, 1e-12);
  // I(o; z | PEEK) = 1 - H(0.5) over z... by hand: Pr(+) = 0.5; H(o | z) = H(0.55) for either z.
  const double h55 = -(0.55 * std::log2(0.55) + 0.45 * std::log2(0.45));
  EXPECT_NEAR(g.scores[peek], 1.0 - h55, 1e-12);

  MiPlanner two_ahead(m, InformationTarget::Object, {}, {2, 3});
  EXPECT_EQ(two_ahead.name(), "mi");
  const Decision d = two_ahead.select(b, rng);
  EXPECT_EQ(d.action, pull);
  EXPECT_EQ(two_ahead.last_depth(), 2);
  // PULL then ROTATE: LOOK reads the face, 0.99 against 0.01, so 1 - H(0.99) bits.
  const double h99 = -(0.99 * std::log2(0.99) + 0.01 * std::log2(0.01));
  EXPECT_NEAR(d.scores[pull], 1.0 - h99, 1e-12);
  EXPECT_LT(d.scores[peek], d.scores[pull]);
}

}  // namespace
}  // namespace aspectlab
