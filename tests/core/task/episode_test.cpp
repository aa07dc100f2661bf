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
