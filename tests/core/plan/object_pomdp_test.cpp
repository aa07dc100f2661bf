#include "core/plan/object_pomdp.hpp"

#include <set>
#include <sstream>

#include <gtest/gtest.h>

#include "../../support/tiny_model.hpp"
#include "core/belief/bayes_filter.hpp"
#include "core/experiment/recognition_experiment.hpp"
#include "core/plan/planner_registry.hpp"
#include "core/plan/pomdp_planner.hpp"
#include "core/pomdp/hsvi.hpp"
#include "core/pomdp/pomdp_format.hpp"
#include "core/world/model_world.hpp"

namespace aspectlab {
namespace {

ObjectModel two_boxes() { return load_model(testing::source_path("data/models/two-boxes.json")); }

TEST(ObjectPomdp, RecognitionHasTheModelsActionsRecognizeActionsAndASink) {
  const ObjectModel m = testing::tiny_model();
  const ObjectPomdp task = ObjectPomdp::recognition(m);
  const pomdp::Pomdp& p = task.pomdp();
  EXPECT_EQ(p.num_states, 2 * 2 + 1);
  EXPECT_EQ(p.num_actions, 2 + 2);
  EXPECT_EQ(p.action_names[2], "RECOGNIZE-A");
  EXPECT_EQ(p.num_observations, 4);  // PUSH reads SEE and PUSH
  // PUSH on (A, x0): to (A, x1) with 0.6 (Fig. 3.2's P(x'|x,a,o)).
  EXPECT_DOUBLE_EQ(p.T[1].at(task.state(0, 0), task.state(0, 1)), 0.6);
  // Every RECOGNIZE leads to the Sink (Eq. 5.4), which is terminal.
  EXPECT_DOUBLE_EQ(p.T[3].at(task.state(1, 1), task.sink()), 1.0);
  EXPECT_TRUE(p.terminal_states()[std::size_t(task.sink())]);
  // Ω: after SEE (bit 0 = SEE) in x1, SEE+ has 0.2 (Eq. 3.3).
  EXPECT_DOUBLE_EQ(p.Z[0].at(task.state(1, 1), 1), 0.2);
  // Eq. 5.5: RECOGNIZE-i pays Pr(o_i | x): 1 in A's states for RECOGNIZE-A, 0 for RECOGNIZE-B;
  // no other action is rewarded or charged.
  EXPECT_DOUBLE_EQ(p.R(task.state(0, 0), 2), 1.0);
  EXPECT_DOUBLE_EQ(p.R(task.state(0, 0), 3), 0.0);
  EXPECT_DOUBLE_EQ(p.R(task.state(1, 1), 3), 1.0);
  EXPECT_DOUBLE_EQ(p.R(task.state(0, 0), 1), 0.0);
  // The lab's earlier reward stays available to compare.
  const ObjectPomdp tuned = ObjectPomdp::recognition(m, RecognitionRewards::tuned());
  EXPECT_DOUBLE_EQ(tuned.pomdp().R(task.state(0, 0), 3), -100.0);
  EXPECT_DOUBLE_EQ(tuned.pomdp().R(task.state(0, 0), 1), -0.5);
  EXPECT_NE(tuned.key(), task.key());  // a cached policy of one is never used for the other
  EXPECT_NEAR(p.initial.sum(), 1.0, 1e-12);
}

TEST(ObjectPomdp, GoalRewardIsTheProbabilityOfTheGoalObservation) {
  const ObjectModel m = testing::tiny_model();
  const ObjectPomdp task = ObjectPomdp::goal(m, {0, Gamma::Plus, 0.9});
  // Eq. 5.3: PUSH on (A, x0) reaches x0 with 0.4 and x1 with 0.6: 0.4*0.9 + 0.6*0.2.
  EXPECT_NEAR(task.pomdp().R(task.state(0, 0), 1), 0.4 * 0.9 + 0.6 * 0.2, 1e-12);
  EXPECT_NEAR(task.pomdp().R(task.state(1, 1), 0), 0.2, 1e-12);
}

// The names of every line that declares them: legal under Cassandra's grammar (as SARSOP reads
// it) and unique across states, actions and observations.
void expect_strict_names(const std::string& text, const std::string& what) {
  std::set<std::string> seen;
  std::istringstream lines(text);
  std::string line;
  int declared = 0;
  while (std::getline(lines, line)) {
    for (const char* key : {"states:", "actions:", "observations:"}) {
      if (line.rfind(key, 0) != 0) continue;
      ++declared;
      std::istringstream names(line.substr(std::string(key).size()));
      for (std::string n; names >> n;) {
        if (n.find_first_not_of("0123456789") == std::string::npos) continue;  // a count, not names
        EXPECT_TRUE(pomdp::is_cassandra_name(n)) << what << ": " << n;
        EXPECT_TRUE(seen.insert(n).second) << what << ": '" << n << "' is declared twice";
      }
    }
  }
  EXPECT_EQ(declared, 3) << what;
}

// Every task of every shipped model: the file SARSOP would read, read back as the same model
// (its names apart), and solved to the same bounds as the model itself with the same work.
TEST(ObjectPomdp, ExportsAFileThatReadsBackAsTheSameModel) {
  const ObjectPomdp task = ObjectPomdp::recognition(two_boxes());
  pomdp::Pomdp back = pomdp::parse_pomdp(pomdp::format_pomdp(task.pomdp()), "exported.pomdp");
  back.state_names = task.pomdp().state_names;  // written legal: box1.far_tag1+tag2 as box1_far_tag1_tag2
  back.observation_names = task.pomdp().observation_names;
  EXPECT_TRUE(back == task.pomdp());
}

TEST(ObjectPomdp, EveryShippedModelExportsUnderTheStrictGrammarAndSolvesTheSame) {
  int exported = 0;
  for (const char* file :
       {"data/models/two-boxes.json", "data/models/mallet.json", "data/models/four-objects.json",
        "data/models/baselines/mallet-handmade.json", "data/models/baselines/two-boxes-geometry.json"}) {
    const ObjectModel m = load_model(testing::source_path(file));
    std::vector<ObjectPomdp> tasks{ObjectPomdp::recognition(m)};
    for (std::size_t j = 0; j < m.num_programs(); ++j)
      if (m.programs[j].kind == ProgramKind::Manual) {  // the last manual program as a goal
        tasks.erase(tasks.begin() + 1, tasks.end());
        tasks.push_back(ObjectPomdp::goal(m, {j, Gamma::Plus, 0.95}));
      }
    for (const ObjectPomdp& task : tasks) {
      const std::string what = std::string(file) + " " + task.key();
      const std::string text = pomdp::format_pomdp(task.pomdp());
      expect_strict_names(text, what);
      pomdp::Pomdp back = pomdp::parse_pomdp(text, what);
      back.state_names = task.pomdp().state_names;
      back.action_names = task.pomdp().action_names;
      back.observation_names = task.pomdp().observation_names;
      EXPECT_TRUE(back == task.pomdp()) << what;
      pomdp::SolverOptions o;
      o.stop = Termination::work(40);
      const auto direct = pomdp::solve_hsvi(task.pomdp(), o), read = pomdp::solve_hsvi(back, o);
      EXPECT_EQ(direct.final.lower, read.final.lower) << what;
      EXPECT_EQ(direct.final.upper, read.final.upper) << what;
      ++exported;
    }
  }
  EXPECT_EQ(exported, 10);
}

TEST(ObjectPomdp, ObservationsIndexTheProgramsReadAfterTheAction) {
  const ObjectModel m = testing::tiny_model();
  const ObjectPomdp task = ObjectPomdp::recognition(m);
  Observation z{{{0, Gamma::Minus}, {1, Gamma::Plus}}};
  EXPECT_EQ(task.observation_of(1, z), 2);  // bit 1 = PUSH
}

TEST(PomdpPlanner, RecognisesEachBoxWithAccuracyOfAtLeast98PercentOver200Trials) {
  const ObjectModel m = two_boxes();
  ModelWorld world(m);
  struct Null final : EventSink {
    void on_step(const Step&) override {}
  } sink;
  TrialHooks hooks{[&](int, std::uint64_t) -> EventSink& { return sink; }, nullptr};
  const auto s = run_recognition_experiment(m, world, "pomdp", "bayes", 200, 1, {}, hooks);
  EXPECT_GE(s.accuracy(), 0.98);
  for (std::size_t o = 0; o < m.num_objects(); ++o) {
    int n = 0;
    for (int c : s.confusion[o]) n += c;
    EXPECT_GE(double(s.confusion[o][o]) / n, 0.95) << m.objects[o].name;  // each box, not just on average
  }
}

TEST(PomdpPlanner, TheGoalPolicyMakesTag4Visible) {
  const ObjectModel m = two_boxes();
  const std::size_t tag4 = *m.find_program("TRACK-tag4");
  auto task = std::make_shared<const ObjectPomdp>(ObjectPomdp::goal(m, {tag4, Gamma::Plus, 0.95}));
  PomdpPlanner planner(task, solve_policy(*task));
  BayesFilter filter(m);
  ModelWorld world(m);
  struct Null final : EventSink {
    void on_step(const Step&) override {}
  } sink;
  EpisodeConfig c;
  c.max_actions = 30;
  c.goal = Reading{tag4, Gamma::Plus};
  int reached = 0, shown = 0;
  for (int i = 0; i < 50; ++i) {
    const EpisodeResult r =
        run_episode(world, filter, planner, sink, {m.find_object("box1"), std::nullopt}, trial_seed(9, i), c);
    reached += r.goal_reached;
    shown += r.goal_true;
    EXPECT_EQ(r.goal_true, r.goal_reached && world.true_aspect().find("tag4") != std::string::npos);
  }
  EXPECT_GE(reached, 48);
  // A false detection (3% per look) can stop a trial early; the world must show tag 4 in nearly all.
  EXPECT_GE(shown, 45);
}

}  // namespace
}  // namespace aspectlab
