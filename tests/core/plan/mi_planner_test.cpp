#include "core/plan/mi_planner.hpp"

#include <gtest/gtest.h>

#include "../../support/tiny_model.hpp"
#include "core/belief/bayes_filter.hpp"
#include "core/plan/random_planner.hpp"

namespace aspectlab {
namespace {

// Two objects that look alike until PROBE, a manual program, is run: only PROBE informs.
ObjectModel probe_model() {
  return model_from_json(nlohmann::json::parse(R"({
    "format": "aspectlab.model/1", "name": "probe",
    "programs": [{"name": "LOOK", "kind": "visual"}, {"name": "PROBE", "kind": "manual"}, {"name": "WAVE", "kind": "manual"}],
    "aspects": [{"name": "a", "p_plus": {"LOOK": 0.9, "PROBE": 0.95, "WAVE": 0.5}},
                {"name": "b", "p_plus": {"LOOK": 0.9, "PROBE": 0.05, "WAVE": 0.5}}],
    "objects": [{"name": "one", "prior": {"a": 1}}, {"name": "two", "prior": {"b": 1}}]
  })"),
                         "probe");
}

TEST(MiPlanner, ScoresEveryActionAndChoosesTheMostInformative) {
  const ObjectModel m = probe_model();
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
  const ObjectModel m = probe_model();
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
  const ObjectModel m = probe_model();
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

}  // namespace
}  // namespace aspectlab
