#include "core/model/atg.hpp"

#include <gtest/gtest.h>

#include "core/model/model_json.hpp"
#include "core/plan/atg_planner.hpp"

namespace aspectlab {
namespace {

const ObjectModel& mallet() {
  static const ObjectModel m =
      load_model(std::string(ASPECTLAB_SOURCE_DIR) + "/data/models/baselines/mallet-handmade.json");
  return m;
}

std::size_t aspect(const std::string& n) { return *mallet().find_aspect(n); }
std::size_t action(const std::string& n) { return *mallet().find_program(n); }

TEST(Atg, NodesAreTheAspectsAndEdgesTheActionsAboveTheThreshold) {
  const Atg g = build_atg(mallet(), 0, 0.05);
  EXPECT_TRUE(g.has_node(aspect("in-reach")));
  EXPECT_TRUE(g.has_node(aspect("held-by-handle")));
  bool grasp_edge = false;
  for (const AtgEdge& e : g.edges) {
    EXPECT_NE(e.from, e.to);
    EXPECT_GE(e.p, 0.05);
    grasp_edge |= e.from == aspect("in-reach") && e.to == aspect("held-by-handle") && e.action == action("GRASP-red");
  }
  EXPECT_TRUE(grasp_edge);
  // A higher threshold prunes the unlikely edges (PULL fails 1 time in 10 from a far head grasp).
  const Atg pruned = build_atg(mallet(), 0, 0.2);
  EXPECT_LT(pruned.edges.size(), g.edges.size());
  for (const AtgEdge& e : pruned.edges) EXPECT_GE(e.p, 0.2);
}

TEST(Atg, ExportsJsonAndDot) {
  const Atg g = build_atg(mallet(), 0);
  const nlohmann::json j = atg_to_json(mallet(), g);
  EXPECT_EQ(j["format"], "aspectlab.atg/1");
  EXPECT_EQ(j["nodes"].size(), g.nodes.size());
  EXPECT_EQ(j["edges"].size(), g.edges.size());
  EXPECT_EQ(j["nodes"][0]["states"].size(), mallet().num_programs());
  // What each aspect means in full: P(+ | x) of every program, agreeing with its + pattern.
  const ObjectModel m = mallet();
  for (const auto& n : j["nodes"]) {
    ASSERT_EQ(n["p_plus"].size(), m.num_programs());
    for (const auto& [program, p] : n["p_plus"].items())
      EXPECT_EQ(n["states"][program], p.get<double>() >= 0.5 ? "+" : "-") << program;
  }
  const std::string dot = atg_to_dot(mallet(), g);
  EXPECT_EQ(dot.rfind("digraph \"ATG mallet-handmade/mallet\" {", 0), 0u);
  EXPECT_NE(dot.find("\"in-reach\" -> \"held-by-handle\" [label=\"GRASP-red 0.95\"];"), std::string::npos) << dot;
  EXPECT_EQ(dot.back(), '\n');
  EXPECT_NE(dot.find("}\n"), std::string::npos);
}

// What running a program from an aspect reads, as the filter reads it: in the aspect it leads to.
TEST(AtgPlanner, AnAspectAffordsWhatRunningTheProgramFromItReads) {
  EXPECT_NEAR(affordance(mallet(), 0, action("LIFT"), aspect("held-by-handle")), 0.95, 1e-12);  // -> lifted
  EXPECT_NEAR(affordance(mallet(), 0, action("LIFT"), aspect("held-by-head")), 0.05, 1e-12);    // slips: in-reach
  EXPECT_NEAR(affordance(mallet(), 0, action("LIFT"), aspect("in-reach")), 0.05, 1e-12);        // nothing held
  // GRASP-red from in-reach: 0.95 to held-by-handle (reads +), 0.05 stays (reads -).
  EXPECT_NEAR(affordance(mallet(), 0, action("GRASP-red"), aspect("in-reach")), 0.95 * 0.95 + 0.05 * 0.05, 1e-12);
}

// V(x) = max(aff(x), γ max_a Σ P(x'|x,a) V(x')), worked by hand on the hand-made mallet.
TEST(AtgPlanner, ValuesAreTheDiscountedChanceOfTheGoalReadingPlus) {
  const AtgValues v = atg_values(mallet(), 0, action("LIFT"), 0.9);
  const double held = affordance(mallet(), 0, action("LIFT"), aspect("held-by-handle"));
  EXPECT_NEAR(v.value[aspect("held-by-handle")], held, 1e-9);  // LIFT at once
  // From in-reach, GRASP-red leads to held-by-handle with 0.95 and stays with 0.05.
  const double in_reach = v.value[aspect("in-reach")];
  EXPECT_NEAR(in_reach, 0.9 * (0.95 * held + 0.05 * in_reach), 1e-6);
  EXPECT_NEAR(v.action[aspect("in-reach")][action("GRASP-red")], in_reach, 1e-9);
  // Every step away from the goal costs: the far presentation is worth less than in-reach.
  EXPECT_LT(v.value[aspect("handle-out-of-reach")], in_reach);
}

TEST(AtgPlanner, ThePlanFollowsTheBestActionAlongItsMostProbableSuccessor) {
  const AtgValues v = atg_values(mallet(), 0, action("LIFT"));
  const auto direct = atg_plan(mallet(), v, 0, aspect("in-reach"));
  ASSERT_TRUE(direct);
  EXPECT_EQ(direct->actions, (std::vector<std::size_t>{action("GRASP-red"), action("LIFT")}));  // Fig. 3.4
  EXPECT_EQ(direct->aspects, std::vector<std::size_t>{aspect("held-by-handle")});
  const auto around = atg_plan(mallet(), v, 0, aspect("handle-out-of-reach"));
  ASSERT_TRUE(around);  // Fig. 3.5
  EXPECT_EQ(around->actions,
            (std::vector<std::size_t>{action("GRASP-wood"), action("PULL"), action("GRASP-red"), action("LIFT")}));
}

// An outcome the model spreads over two aspects counts both: a path whose first edge is split
// 0.5/0.5 between two aspects that each afford the goal beats a surer-looking detour.
TEST(AtgPlanner, CountsEveryAspectAnOutcomeIsSpreadOver) {
  ObjectModel m;
  m.programs = {{"GRASP", ProgramKind::Manual}, {"NUDGE", ProgramKind::Manual}, {"LIFT", ProgramKind::Manual}};
  const auto pattern = [](double lift) { return std::vector<double>{0.5, 0.5, lift}; };
  m.aspects = {{"start", pattern(0.01)},
               {"held-seen", pattern(0.99)},
               {"held-hidden", pattern(0.99)},
               {"nudged", pattern(0.01)},
               {"lifted", pattern(0.99)}};
  ObjectClass c;
  c.name = "thing";
  c.prior = {1, 0, 0, 0, 0};
  c.transition.assign(3, std::vector<TransitionRow>(5));
  for (std::size_t a = 0; a < 3; ++a)
    for (std::size_t x = 0; x < 5; ++x) c.transition[a][x] = {{x, 1.0}};
  c.transition[0][0] = {{1, 0.5}, {2, 0.5}};  // GRASP: the arm hides the feature half the time
  c.transition[1][0] = {{3, 1.0}};            // NUDGE, then GRASP surely: one step longer
  c.transition[0][3] = {{1, 0.6}, {0, 0.4}};
  c.transition[2][1] = {{4, 1.0}};
  c.transition[2][2] = {{4, 1.0}};
  m.objects = {c};
  const AtgValues v = atg_values(m, 0, 2);
  EXPECT_NEAR(v.action[0][0], 0.9 * 0.99, 1e-9);  // both halves lift
  const auto plan = atg_plan(m, v, 0, 0);
  ASSERT_TRUE(plan);
  EXPECT_EQ(plan->actions, (std::vector<std::size_t>{0, 2}));
}

// A belief certain of the mallet in aspect x: what the planner takes as observed.
Belief certain(std::size_t x) {
  Eigen::MatrixXd p = Eigen::MatrixXd::Zero(Eigen::Index(mallet().num_objects()), Eigen::Index(mallet().num_aspects()));
  p(0, Eigen::Index(x)) = 1;
  return Belief(p);
}

TEST(AtgPlanner, ReplansWhenAnEdgeFailsThenRunsTheGoalProgramAndIsDone) {
  AtgPlanner planner(mallet(), action("LIFT"));
  planner.begin_episode();
  Rng rng(1);
  // The world of Fig. 3.5: the mallet looked in reach, but grasping the handle reveals it is not.
  std::size_t world = aspect("in-reach");
  bool revealed = false;
  std::vector<std::size_t> executed;
  for (int k = 0; k < 10; ++k) {
    const Decision d = planner.select(certain(world), rng);
    if (d.done) break;
    const std::size_t a = d.action;
    executed.push_back(a);
    EXPECT_GT(d.scores[a], 0.0);
    if (a == action("GRASP-red") && !revealed) {
      revealed = true;
      world = aspect("handle-out-of-reach");
    } else if (a == action("GRASP-wood")) {
      world = aspect("held-by-head-far");
    } else if (a == action("PULL")) {
      world = aspect("in-reach");
    } else if (a == action("GRASP-red")) {
      world = aspect("held-by-handle");
    }
  }
  EXPECT_EQ(planner.replans(), 1);
  EXPECT_EQ(executed, (std::vector<std::size_t>{action("GRASP-red"), action("GRASP-wood"), action("PULL"),
                                                action("GRASP-red"), action("LIFT")}));
  EXPECT_EQ(planner.believed().front(), "in-reach");
  planner.begin_episode();  // a new episode forgets the last one
  EXPECT_EQ(planner.replans(), 0);
  EXPECT_EQ(planner.select(certain(aspect("in-reach")), rng).action, action("GRASP-red"));
}

TEST(AtgPlanner, SaysWhenNoPathIsLeft) {
  // A mallet no aspect of which affords LIFT: no plan, and the planner is done at once.
  ObjectModel unliftable = mallet();
  for (auto& x : unliftable.aspects) x.p_plus[action("LIFT")] = 0;
  EXPECT_FALSE(atg_plan(unliftable, atg_values(unliftable, 0, action("LIFT")), 0, aspect("in-reach")));
  AtgPlanner planner(unliftable, action("LIFT"));
  planner.begin_episode();
  Rng rng(1);
  EXPECT_TRUE(planner.select(certain(aspect("in-reach")), rng).done);
}

}  // namespace
}  // namespace aspectlab
