#include "core/task/episode.hpp"

#include <gtest/gtest.h>

#include "../../support/tiny_model.hpp"
#include "core/belief/bayes_filter.hpp"
#include "core/experiment/recognition_experiment.hpp"
#include "core/plan/mi_planner.hpp"
#include "core/plan/random_planner.hpp"
#include "core/task/step_json.hpp"
#include "core/world/model_world.hpp"

namespace aspectlab {
namespace {

struct Recorder final : EventSink {
  std::vector<Step> steps;
  void on_step(const Step& s) override { steps.push_back(s); }
};

ObjectModel two_boxes() { return load_model(testing::source_path("data/models/two-boxes.json")); }

TEST(Episode, EmitsTheInitialObservationThenOneStepPerAction) {
  const ObjectModel m = two_boxes();
  ModelWorld world(m);
  BayesFilter filter(m);
  MiPlanner planner(m);
  Recorder sink;
  const EpisodeResult r = run_episode(world, filter, planner, sink, {m.find_object("box2"), std::nullopt}, 7, {});
  ASSERT_EQ(int(sink.steps.size()), r.actions + 1);
  EXPECT_FALSE(sink.steps[0].action);
  EXPECT_TRUE(sink.steps[0].scores.empty());
  for (int i = 1; i < int(sink.steps.size()); ++i) {
    EXPECT_EQ(sink.steps[std::size_t(i)].index, i);
    EXPECT_TRUE(sink.steps[std::size_t(i)].action);
    EXPECT_EQ(sink.steps[std::size_t(i)].scores.size(), m.num_actions());
  }
  EXPECT_EQ(m.objects[r.truth].name, "box2");
  EXPECT_EQ(r.reason, StopReason::Recognized);
  EXPECT_GE(r.confidence, 0.99);
  EXPECT_NEAR(sink.steps.back().belief.objects()[Eigen::Index(r.recognized)], r.confidence, 1e-12);
}

TEST(Episode, ReplaysExactlyFromItsSeed) {
  const ObjectModel m = two_boxes();
  auto actions = [&](std::uint64_t seed) {
    ModelWorld world(m);
    BayesFilter filter(m);
    MiPlanner planner(m);
    Recorder sink;
    run_episode(world, filter, planner, sink, {}, seed, {});
    std::vector<std::string> out;
    for (const Step& s : sink.steps) out.push_back(step_to_json(m, s).dump());
    return out;
  };
  EXPECT_EQ(actions(123), actions(123));
}

TEST(Episode, StopsWhenTheBudgetIsSpent) {
  const ObjectModel m = two_boxes();
  ModelWorld world(m);
  BayesFilter filter(m);
  RandomPlanner planner(m.num_actions());
  Recorder sink;
  EpisodeConfig c;
  c.max_actions = 2;
  c.recognition_threshold = 1.0;  // unreachable with noisy programs
  const EpisodeResult r = run_episode(world, filter, planner, sink, {}, 5, c);
  EXPECT_EQ(r.reason, StopReason::BudgetSpent);
  EXPECT_EQ(r.actions, 2);
  // Undecided: never correct, whichever object the belief leans to.
  EXPECT_FALSE(r.decided);
  EXPECT_FALSE(r.correct);
}

// A batch whose every trial spends its budget has accuracy 0 and every trial in the undecided
// column, though the belief's argmax is right about half the time.
TEST(RecognitionExperiment, UndecidedTrialsAreNeverCorrectAndHaveTheirOwnColumn) {
  const ObjectModel m = two_boxes();
  ModelWorld world(m);
  EpisodeConfig c;
  c.max_actions = 1;
  c.recognition_threshold = 1.0;
  Recorder sink;
  TrialHooks hooks{[&](int, std::uint64_t) -> EventSink& { return sink; }, nullptr};
  const RecognitionSummary s = run_recognition_experiment(m, world, "random", "bayes", 20, 3, c, hooks);
  EXPECT_EQ(s.undecided, 20);
  EXPECT_EQ(s.correct, 0);
  EXPECT_EQ(s.accuracy(), 0.0);
  const nlohmann::json j = s.to_json(m);
  EXPECT_EQ(j["confusion"]["box1"]["undecided"].get<int>() + j["confusion"]["box2"]["undecided"].get<int>(), 20);
  EXPECT_EQ(j["undecided_rate"], 1.0);
  EXPECT_EQ(j["accuracy_decided_ci95"], nlohmann::json::array({0.0, 1.0}));  // nothing decided: no information
  // Every trial spent its one action: the histogram of actions per trial says so.
  EXPECT_EQ(j["actions_histogram"], nlohmann::json::array({0, 20}));
}

TEST(RecognitionExperiment, TheActionsHistogramCountsEveryTrialOnce) {
  const ObjectModel m = two_boxes();
  ModelWorld world(m);
  EpisodeConfig c;
  c.max_actions = 8;
  const RecognitionSummary s = run_recognition_experiment(m, world, "mi", "bayes", 30, 5, c, {});
  int trials = 0;
  long actions = 0;
  for (std::size_t k = 0; k < s.actions_histogram.size(); ++k) {
    trials += s.actions_histogram[k];
    actions += long(k) * s.actions_histogram[k];
  }
  EXPECT_EQ(trials, 30);
  EXPECT_EQ(actions, s.total_actions);
  EXPECT_GT(s.actions_histogram.back(), 0);  // no empty bins past the longest trial
}

TEST(RecognitionExperiment, WilsonIntervalsMatchHandComputedValues) {
  // 8 of 10: centre (0.8 + 1.96²/20) / (1 + 1.96²/10) = 0.7167, half-width 0.2266 (Wilson 1927).
  const auto [lo, hi] = wilson_interval(8, 10);
  EXPECT_NEAR(lo, 0.4902, 1e-4);
  EXPECT_NEAR(hi, 0.9433, 1e-4);
  const auto [lo0, hi0] = wilson_interval(0, 50);  // none of 50: from 0, not a degenerate [0, 0]
  EXPECT_EQ(lo0, 0.0);
  EXPECT_NEAR(hi0, 0.0713, 1e-4);
}

TEST(Episode, ACancelFlagStopsItBeforeTheNextAction) {
  const ObjectModel m = two_boxes();
  ModelWorld world(m);
  BayesFilter filter(m);
  MiPlanner planner(m);
  Recorder sink;
  CancelToken cancel;
  cancel.cancel();
  EpisodeConfig c;
  c.stop = Termination().with_cancel(cancel);
  const EpisodeResult r = run_episode(world, filter, planner, sink, {}, 5, c);
  EXPECT_EQ(r.reason, StopReason::Cancelled);
  EXPECT_EQ(r.actions, 0);
  EXPECT_EQ(sink.steps.size(), 1u);
}

TEST(RecognitionExperiment, MiIsAccurateAndNeedsFewerActionsThanRandom) {
  const ObjectModel m = two_boxes();
  ModelWorld world(m);
  Recorder sink;
  TrialHooks hooks{[&](int, std::uint64_t) -> EventSink& { return sink; }, nullptr};
  const auto mi = run_recognition_experiment(m, world, "mi", "bayes", 200, 1, {}, hooks);
  const auto random = run_recognition_experiment(m, world, "random", "bayes", 200, 1, {}, hooks);
  EXPECT_EQ(mi.trials, 200);
  // One-step MI cannot see past PULL on a far box (it looks like a near one): better than random in
  // accuracy and actions, but not the POMDP planner's >= 0.98 (object_pomdp_test).
  EXPECT_GT(mi.accuracy(), random.accuracy());
  EXPECT_LT(mi.mean_actions(), random.mean_actions());
  int total = 0;
  for (const auto& row : mi.confusion)
    for (int c : row) total += c;
  EXPECT_EQ(total, 200);
  const auto j = mi.to_json(m);
  EXPECT_EQ(j["confusion"]["box1"]["box1"].get<int>() + j["confusion"]["box2"]["box2"].get<int>(), mi.correct);
}

}  // namespace
}  // namespace aspectlab
