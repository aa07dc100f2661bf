#include "core/experiment/sequence_tally.hpp"

#include <gtest/gtest.h>

#include "../../support/tiny_model.hpp"

namespace aspectlab {
namespace {

EpisodeResult trial(std::size_t truth, std::vector<std::size_t> actions, bool named = false) {
  EpisodeResult r;
  r.truth = r.recognized = truth;
  r.sequence = std::move(actions);
  r.actions = int(r.sequence.size());
  r.decided = true;
  r.named_by_planner = named;
  r.reason = StopReason::Recognized;
  return r;
}

TEST(SequenceTally, CountsWholePlansPerObjectShownMostFrequentFirst) {
  const ObjectModel m = testing::tiny_model();  // SEE 0, PUSH 1; objects A, B
  SequenceTally t;
  t.add(trial(0, {1, 0}));
  t.add(trial(1, {1}));
  t.add(trial(1, {1}));
  t.add(trial(0, {1}));
  t.add(trial(1, {1}, true));  // the planner named B: RECOGNIZE-B closes the plan
  EXPECT_EQ(t.count(m, "PUSH"), 3);
  EXPECT_EQ(t.count(m, "PUSH", 1), 2);
  EXPECT_EQ(t.count(m, "PUSH SEE"), 1);
  EXPECT_EQ(t.count(m, "PUSH RECOGNIZE-B", 1), 1);
  EXPECT_EQ(t.count(m, "SEE PUSH"), 0);  // a whole plan, not a part of one
  const nlohmann::json j = t.to_json(m);
  ASSERT_EQ(j.size(), 4u);
  EXPECT_EQ(j[0], (nlohmann::json{{"sequence", "PUSH"}, {"object", "B"}, {"trials", 2}}));
}

TEST(SequenceTally, AnUndecidedTrialHasNoRecognizeAtTheEnd) {
  const ObjectModel m = testing::tiny_model();
  SequenceTally t;
  EpisodeResult r = trial(0, {1, 1}, true);
  r.decided = false;
  r.reason = StopReason::BudgetSpent;
  t.add(r);
  EXPECT_EQ(t.count(m, "PUSH PUSH"), 1);
}

}  // namespace
}  // namespace aspectlab
