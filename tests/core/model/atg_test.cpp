#include "core/model/atg.hpp"

#include <gtest/gtest.h>

#include "core/model/model_json.hpp"
#include "core/plan/atg_planner.hpp"

namespace aspectlab {
namespace {

const ObjectModel& mallet() {
  static const ObjectModel m = load_model(std::string(ASPECTLAB_SOURCE_DIR) + "/data/models/mallet.json");
  return m;
}

std::size_t aspect(const std::string& n) { return *mallet().find_aspect(n); }
std::size_t action(const std::string& n) { return *mallet().find_program(n); }

// The goal of the mallet task: an aspect that affords LIFT.
bool affords_lift(std::size_t x) { return mallet().aspects[x].p_plus[action("LIFT")] >= 0.5; }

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
  const std::string dot = atg_to_dot(mallet(), g);
  EXPECT_EQ(dot.rfind("digraph \"ATG mallet/mallet\" {", 0), 0u);
  EXPECT_NE(dot.find("\"in-reach\" -> \"held-by-handle\" [label=\"GRASP-red 0.95\"];"), std::string::npos) << dot;
  EXPECT_EQ(dot.back(), '\n');
  EXPECT_NE(dot.find("}\n"), std::string::npos);
}

TEST(AtgPlanner, TakesTheMostProbablePath) {
  const Atg g = build_atg(mallet(), 0);
  const auto direct = most_probable_path(g, aspect("in-reach"), affords_lift);
  ASSERT_TRUE(direct);
  EXPECT_EQ(direct->actions, std::vector<std::size_t>{action("GRASP-red")});
  EXPECT_NEAR(direct->probability, 0.95, 1e-9);
  const auto around = most_probable_path(g, aspect("handle-out-of-reach"), affords_lift);
  ASSERT_TRUE(around);
  EXPECT_EQ(around->actions, (std::vector<std::size_t>{action("GRASP-wood"), action("PULL"), action("GRASP-red")}));
}

TEST(AtgPlanner, ReplansWhenAnEdgeFails) {
  const Atg g = build_atg(mallet(), 0);
  // The world of Fig. 3.5: the mallet looked in reach, but grasping the handle reveals it is not.
  std::size_t world = aspect("in-reach");
  bool revealed = false;
  const auto act = [&](std::size_t a) {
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
    return world;
  };
  const AtgRun run = run_atg_plan(g, aspect("in-reach"), affords_lift, act);
  EXPECT_TRUE(run.reached);
  EXPECT_EQ(run.replans, 1);
  EXPECT_EQ(run.executed,
            (std::vector<std::size_t>{action("GRASP-red"), action("GRASP-wood"), action("PULL"), action("GRASP-red")}));
}

TEST(AtgPlanner, SaysWhenNoPathIsLeft) {
  const Atg g = build_atg(mallet(), 0);
  const auto none = most_probable_path(g, aspect("in-reach"), [](std::size_t) { return false; });
  EXPECT_FALSE(none);
  const AtgRun run = run_atg_plan(
      g, aspect("in-reach"), [](std::size_t) { return false; }, [](std::size_t) { return 0; });
  EXPECT_FALSE(run.reached);
  EXPECT_TRUE(run.executed.empty());
}

}  // namespace
}  // namespace aspectlab
