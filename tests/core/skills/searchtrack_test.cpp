#include "core/skills/searchtrack.hpp"

#include "core/skills/hierarchical_program.hpp"

#include <map>

#include <gtest/gtest.h>

#include <cmath>

namespace aspectlab::skills {
namespace {

// A deterministic chain of controller states: from state k, action 1 moves to k+1, action 0
// stays; reaching the last state pays 1 and ends. The known optimal policy is action 1 everywhere.
TEST(QLearning, ConvergesToTheKnownPolicyOfADeterministicMdp) {
  const std::size_t n = 6;
  QLearner q(n, 2, 0.5, 0.9, 0.2);
  Rng rng(1);
  for (int episode = 0; episode < 300; ++episode) {
    std::size_t s = 0;
    for (int t = 0; t < 50 && s + 1 < n; ++t) {
      const std::size_t a = q.choose(s, rng);
      const std::size_t next = a == 1 ? s + 1 : s;
      const bool done = next + 1 == n;
      q.update(s, a, done ? 1.0 : 0.0, next, done);
      s = next;
    }
  }
  for (std::size_t s = 0; s + 1 < n; ++s) {
    EXPECT_EQ(q.greedy(s), 1u) << "state " << s;
    // Q*(s, 1) = γ^(n-2-s): one step closer to the reward per state.
    EXPECT_NEAR(q.q(s, 1), std::pow(0.9, double(n - 2 - s)), 0.05) << "state " << s;
  }
}

TEST(SearchDistribution, StartsUniformAndLearnsWhereTrackConverged) {
  SearchDistribution m({-1, 1}, {-0.5, 0.5}, 20, 10);
  EXPECT_NEAR(m.mass_within({0, 0}, 0.2, false), m.mass_within({0.6, 0.2}, 0.2, false), 1e-9);  // uniform
  for (int i = 0; i < 50; ++i) m.add({0.55, 0.2});
  EXPECT_EQ(m.presentations(), 50);
  EXPECT_DOUBLE_EQ(m.mass_within({0.55, 0.2}, 0.1, true), 1.0);  // all that was learned sits there
  Rng rng(2);
  int near = 0;
  for (int i = 0; i < 2000; ++i) {
    const auto u = m.sample(rng);
    EXPECT_GE(u[0], -1);
    EXPECT_LE(u[0], 1);
    near += std::hypot(u[0] - 0.55, u[1] - 0.2) < 0.1;
  }
  // 50 counts in one bin against 200 pseudo-counts: about a fifth of the samples land there.
  EXPECT_NEAR(near / 2000.0, 51.0 / 250.0, 0.04);
  EXPECT_EQ(m.to_json()["counts"].size(), 10u);
}

TEST(SearchTrack, StatesAreWrittenAsInFigure2_1) {
  const StState s{control::ControllerState::Transient, control::ControllerState::NoReference};
  EXPECT_EQ(s.name(), "[0 -]");
  EXPECT_EQ(StState{}.name(), "[X X]");
  EXPECT_EQ(to_string(StAction::SearchSubjectToTrack), "S◁T");
  EXPECT_NE(s.index(), StState{}.index());
}

// A one-dimensional effector and a signal at `where` (none when `where` is empty): SEARCH reaches
// its reference in a period; TRACK converges, in two periods, when the signal is within 0.15.
class LineWorld final : public SearchTrackEnvironment {
 public:
  std::optional<double> where;
  int presented = 0;
  void present(std::uint64_t) override {
    ++presented;
    u_ = 0;
    tracking_ = 0;
  }
  std::array<double, 2> effector() const override { return {u_, 0}; }
  StState step(StAction a, const std::array<double, 2>& reference) override {
    StState s;
    if (a != StAction::Track) {
      u_ = reference[0];
      s.search = control::ControllerState::Converged;
    }
    if (a != StAction::Search) {
      if (!where || std::abs(*where - u_) > 0.15) {
        tracking_ = 0;
        s.track = control::ControllerState::NoReference;
      } else {
        s.track = ++tracking_ >= 2 ? control::ControllerState::Converged : control::ControllerState::Transient;
      }
    }
    return s;
  }

 private:
  double u_ = 0;
  int tracking_ = 0;
};

TEST(HierarchicalProgram, ReportsItsStateLikeAController) {
  LineWorld first, second;
  first.where = 0.5;
  second.where = -0.3;
  SearchTrackOptions o;
  o.max_samples = 30;
  SearchTrackSchema a(SearchDistribution({-1, 1}, {0, 1}, 10, 1), o), b(SearchDistribution({-1, 1}, {0, 1}, 10, 1), o);
  const std::vector<ProgramStage> program{{"find", &a, &first}, {"grip", &b, &second}};
  Rng rng(3);
  int tracked = 0;
  for (int i = 0; i < 40; ++i) {
    const ProgramOutcome r = run_program(program, rng, true);
    if (i >= 30) tracked += r.state == control::ControllerState::Converged;
  }
  EXPECT_GE(tracked, 9);  // learned: the program converges
  const ProgramOutcome done = run_program(program, rng, false);
  EXPECT_EQ(done.state, control::ControllerState::Converged);
  EXPECT_EQ(done.trajectory(), "11");

  // Nothing to grip: the second schema is absorbed after its N samples, and so is the program.
  second.where.reset();
  const ProgramOutcome absorbed = run_program(program, rng, false);
  EXPECT_EQ(absorbed.state, control::ControllerState::NoReference);
  EXPECT_EQ(absorbed.trajectory(), "1-");
  EXPECT_EQ(absorbed.stages[1].trial.samples, o.max_samples);

  // Nothing to find: the program stops at the first stage; the second never starts.
  first.where.reset();
  const int before = second.presented;
  EXPECT_EQ(run_program(program, rng, false).trajectory(), "-");
  EXPECT_EQ(second.presented, before);
}

// Fig. 2.1's policy, judged on the visited states only: S◁T from [X X], T or T◁S while tracked, S
// where no target is there; a state never visited says nothing.
TEST(SearchTrack, APolicyIsJudgedAgainstFigure2_1OnTheStatesItVisited) {
  const auto row = [](const std::string& state, const char* action) {
    return nlohmann::json{{"state", state},
                          {"visits", action ? 3 : 0},
                          {"greedy", action ? nlohmann::json(action) : nlohmann::json(nullptr)},
                          {"q", nlohmann::json::object()}};
  };
  nlohmann::json table = {row("[X X]", "S◁T"), row("[0 1]", "T◁S"), row("[X -]", "S"), row("[1 1]", nullptr)};
  std::string why;
  EXPECT_TRUE(matches_fig_2_1(table, &why)) << why;
  table[0]["greedy"] = "T";
  EXPECT_FALSE(matches_fig_2_1(table, &why));
  EXPECT_EQ(why, "[X X] takes T, the dissertation's policy S◁T");
  table[0]["greedy"] = "S◁T";
  table[2]["greedy"] = "T";
  EXPECT_FALSE(matches_fig_2_1(table, &why));
  EXPECT_EQ(why, "[X -] takes T, the dissertation's policy S");
  table = {row("[X X]", nullptr)};
  EXPECT_FALSE(matches_fig_2_1(table, &why));
  EXPECT_EQ(why, "[X X] never visited");
}

// Fig. 2.1a's graph: each visited state with its greedy action, and the states that action was
// seen to lead to, their shares summing to one per state (where the action was ever taken).
TEST(SearchTrack, ItsPolicyGraphFollowsTheGreedyActionFromEveryVisitedState) {
  LineWorld world;
  world.where = 0.5;
  SearchTrackOptions o;
  o.max_samples = 30;
  SearchTrackSchema schema(SearchDistribution({-1, 1}, {0, 1}, 10, 1), o);
  Rng rng(5);
  for (int i = 0; i < 30; ++i) schema.run_trial(world, rng, true);
  const nlohmann::json g = schema.policy_graph();
  std::map<std::string, std::string> greedy;
  for (const auto& row : schema.policy_table())
    if (!row["greedy"].is_null()) greedy[row["state"]] = row["greedy"];
  ASSERT_EQ(g["nodes"].size(), greedy.size());
  for (const auto& n : g["nodes"]) EXPECT_EQ(n["greedy"], greedy.at(n["state"]));
  std::map<std::string, double> share;
  for (const auto& e : g["edges"]) {
    EXPECT_EQ(e["action"], greedy.at(e["from"])) << e.dump();  // only the policy's own action
    EXPECT_GT(e["count"].get<int>(), 0);
    share[e["from"]] += e["p"].get<double>();
  }
  ASSERT_FALSE(share.empty());
  for (const auto& [state, p] : share) EXPECT_NEAR(p, 1.0, 1e-12) << state;
  EXPECT_TRUE(share.count("[X X]"));  // every trial starts there
}

TEST(SearchDistribution, SaysHowMuchOfItIsStillThePrior) {
  SearchDistribution d({-1, 1}, {-1, 1}, 20, 12);  // 240 bins, one prior count each
  EXPECT_DOUBLE_EQ(d.prior_share(), 1.0);
  for (int i = 0; i < 50; ++i) d.add({0.1, 0.1});
  EXPECT_DOUBLE_EQ(d.prior_share(), 240.0 / 290.0);  // about 83% after 50 presentations
}

}  // namespace
}  // namespace aspectlab::skills
