#include "core/pomdp/pomdpx_format.hpp"

#include <filesystem>
#include <vector>

#include <gtest/gtest.h>

#include "../../support/bisimulation.hpp"
#include "../../support/pomdp_files.hpp"
#include "core/pomdp/pomdp_format.hpp"

namespace aspectlab::pomdp {
namespace {

namespace fs = std::filesystem;

using testing::pomdpx_benchmarks;

using testing::kDoorLightFunctions;
using testing::kDoorLightVariables;
using testing::pomdpx_document;

std::string error_of(const std::string& text) {
  try {
    parse_pomdpx(text, "test.pomdpx");
  } catch (const FormatError& e) { return e.what(); }
  return "(accepted)";
}

// The hand-computed model: state = door * 3 + light, door most significant.
TEST(PomdpxFormat, ReadsWildcardsIdentityUniformOverridesAndFoldsRewardsOnTheNextState) {
  const FactoredPomdp f = parse_pomdpx(pomdpx_document(kDoorLightVariables, kDoorLightFunctions), "test.pomdpx");
  const Pomdp& m = f.pomdp;
  ASSERT_EQ(m.num_states, 6);
  EXPECT_EQ(m.num_actions, 2);
  // The door is fully observed and moves by chance (push opens it with 0.8): its value after the
  // step joins the sensor's reading, observation = seen * 2 + door.
  EXPECT_EQ(m.num_observations, 4);
  EXPECT_EQ(f.observed_in_flat, std::vector<std::size_t>{0});
  EXPECT_EQ(m.observation_names[3], "bright_open");
  EXPECT_TRUE(f.notes.empty());
  EXPECT_DOUBLE_EQ(m.discount, 0.9);
  EXPECT_EQ(m.state_names[4], "open_s1");
  EXPECT_EQ(m.action_names[1], "push");
  ASSERT_EQ(f.state_variables.size(), 2u);
  EXPECT_TRUE(f.state_variables[0].fully_observed);
  EXPECT_FALSE(f.state_variables[1].fully_observed);
  EXPECT_EQ(f.value_of(4, 0), 1);
  EXPECT_EQ(f.value_of(4, 1), 1);
  // b0: door shut, light uniform.
  for (int s = 0; s < 3; ++s) EXPECT_NEAR(m.initial[s], 1.0 / 3, 1e-12);
  for (int s = 3; s < 6; ++s) EXPECT_EQ(m.initial[s], 0.0);
  // wait keeps everything; push opens a shut door with 0.8, an open one stays open (later entries win).
  EXPECT_DOUBLE_EQ(m.T[0].at(1, 1), 1.0);
  EXPECT_DOUBLE_EQ(m.T[1].at(2, 2), 0.2);
  EXPECT_DOUBLE_EQ(m.T[1].at(2, 5), 0.8);
  EXPECT_DOUBLE_EQ(m.T[1].at(5, 5), 1.0);
  EXPECT_DOUBLE_EQ(m.T[1].at(5, 2), 0.0);
  // The sensor reads the light after the step, the same for both actions (*).
  EXPECT_DOUBLE_EQ(m.Z[0].at(0, 0), 0.9);  // dark, shut
  EXPECT_DOUBLE_EQ(m.Z[0].at(0, 1), 0.0);  // the door is seen shut
  EXPECT_DOUBLE_EQ(m.Z[1].at(4, 3), 0.5);  // bright, open
  EXPECT_DOUBLE_EQ(m.Z[1].at(5, 3), 0.9);
  // R(s,a) = -1 for push, plus 10 × P(door open after | s, a) when the light was s2.
  EXPECT_DOUBLE_EQ(m.R(2, 0), 0.0);
  EXPECT_DOUBLE_EQ(m.R(2, 1), -1 + 10 * 0.8);
  EXPECT_DOUBLE_EQ(m.R(5, 0), 10.0);
  EXPECT_DOUBLE_EQ(m.R(1, 1), -1.0);
}

TEST(PomdpxFormat, ErrorsNameTheFileTheLineAndTheElement) {
  const std::string good = pomdpx_document(kDoorLightVariables, kDoorLightFunctions);
  auto broken = [&](const std::string& from, const std::string& to) {
    std::string s = good;
    const auto at = s.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    return s.replace(at, from.size(), to);
  };
  EXPECT_EQ(error_of(broken("<Instance>open s2</Instance>", "<Instance>ajar s2</Instance>")),
            "test.pomdpx:31: <Instance>: 'ajar' is not a value of its variable (position 1)");
  EXPECT_EQ(error_of(broken("0.9 0.1 0.5 0.5 0.1 0.9", "0.9 0.1 0.5")),
            "test.pomdpx:26: <ProbTable>: expected 6 numbers for the '-' axes, got 3");
  EXPECT_EQ(error_of(broken("<ProbTable>0.2 0.8</ProbTable>", "<ProbTable>0.2 0.7</ProbTable>")),
            "test.pomdpx:16: <CondProb>: P(door_1 | push shut) sums to 0.9, expected 1 (within 1e-5)");
  EXPECT_EQ(error_of(broken("<Parameter type=\"TBL\">\n<Entry><Instance>wait",
                            "<Parameter type=\"DD\">\n<Entry><Instance>wait")),
            "test.pomdpx:16: <Parameter>: type=\"DD\": only TBL tables are supported, not decision diagrams");
  EXPECT_EQ(error_of(broken("<Parent>light_0</Parent>", "<Parent>lamp_0</Parent>")),
            "test.pomdpx:22: <Parent>: no variable 'lamp_0'");
  EXPECT_EQ(error_of(broken("<Discount>0.9</Discount>", "")), "test.pomdpx:2: <pomdpx>: missing <Discount> element");
  EXPECT_EQ(
      error_of(broken("<CondProb><Var>light_1</Var>", "<CondProb><Var>light_1</Var></CondProb><CondProb><Var>x</Var>")),
      "test.pomdpx:22: <CondProb>: missing <Parent> element");
  const std::string unclosed = error_of(broken("</RewardFunction>", "</RewardFunctio>"));
  EXPECT_EQ(unclosed.rfind("test.pomdpx:32: not well-formed XML", 0), 0u) << unclosed;
  std::string no_light = good;
  no_light.erase(no_light.find("<CondProb><Var>light_1"),
                 no_light.find("</StateTransitionFunction>") - no_light.find("<CondProb><Var>light_1"));
  EXPECT_EQ(error_of(no_light), "test.pomdpx:15: <StateTransitionFunction>: no table for 'light_1'");
}

// Files that SARSOP ships in both forms are the same model: T, Z, R, b0 and the discount
// agree entry by entry (the factored file's single variable names the flat file's states).
TEST(PomdpxFormat, TheBenchmarksInBothFormsAreTheSameModel) {
  ASPECTLAB_NEEDS_POMDP_BENCHMARKS();
  for (const auto& [x, flat] : {std::pair{"Tiger.pomdpx", "sarsop_Tiger.pomdp"},
                                {"Hallway.pomdpx", "sarsop_Hallway.pomdp"},
                                {"Hallway2.pomdpx", "sarsop_Hallway2.pomdp"}}) {
    SCOPED_TRACE(x);
    const Pomdp a = load_pomdp(pomdpx_benchmarks() / x), b = load_pomdp(testing::pomdp_benchmarks() / flat);
    ASSERT_EQ(a.num_states, b.num_states);
    ASSERT_EQ(a.num_actions, b.num_actions);
    ASSERT_EQ(a.num_observations, b.num_observations);
    EXPECT_DOUBLE_EQ(a.discount, b.discount);
    EXPECT_LT((a.initial - b.initial).cwiseAbs().maxCoeff(), 1e-9);
    EXPECT_LT((a.R - b.R).cwiseAbs().maxCoeff(), 1e-9);
    for (int act = 0; act < a.num_actions; ++act)
      for (int s = 0; s < a.num_states; ++s) {
        for (int sn = 0; sn < a.num_states; ++sn)
          ASSERT_NEAR(a.T[std::size_t(act)].at(s, sn), b.T[std::size_t(act)].at(s, sn), 1e-9)
              << act << " " << s << " " << sn;
        for (int o = 0; o < a.num_observations; ++o)
          ASSERT_NEAR(a.Z[std::size_t(act)].at(s, o), b.Z[std::size_t(act)].at(s, o), 1e-9)
              << act << " " << s << " " << o;
      }
    EXPECT_EQ(testing::bisimulation_difference(a, b), "");
  }
}

// RockSample[7,8] factors its states (robot position × 8 rocks: 12,800) where the flat file
// merges the exits (12,545): not entry by entry, but the same problem. Model minimization
// puts b0 of both into the same blocks with the same mass.
TEST(PomdpxFormat, RockSample78InBothFormsIsTheSameProblem) {
  ASPECTLAB_NEEDS_POMDP_BENCHMARKS();
  const FactoredPomdp f = load_pomdpx(pomdpx_benchmarks() / "RockSample_7_8.pomdpx");
  EXPECT_EQ(f.pomdp.num_states, 50 * 256);
  EXPECT_TRUE(f.state_variables[0].fully_observed);  // the robot's position
  EXPECT_EQ(testing::bisimulation_difference(f.pomdp, load_pomdp(testing::pomdp_benchmarks() / "RockSample_7_8.pomdp")),
            "");
}

// TagAvoid is not the same problem in both forms: b0, R and Z agree (the factored file's robot
// position, fully observed and starting uncertain, joins the observation: 30 x 29), but 16 of its 4,350
// transition rows do not (the target's escape next to walls: 0.6 / 0.2 / 0.2 in POMDPX, 0.5 /
// 0.25 / 0.25 or another cell in the flat file), so minimization tells them apart; the
// count is asserted so that a change in the reader shows.
TEST(PomdpxFormat, TagAvoidDiffersFromItsFlatFileInSixteenTransitionRows) {
  ASPECTLAB_NEEDS_POMDP_BENCHMARKS();
  const FactoredPomdp x = load_pomdpx(pomdpx_benchmarks() / "TagAvoid.pomdpx");
  const Pomdp& a = x.pomdp;
  const Pomdp b = load_pomdp(testing::pomdp_benchmarks() / "sarsop_TagAvoid.pomdp");
  ASSERT_EQ(a.num_states, b.num_states);
  ASSERT_EQ(a.num_observations, b.num_observations * 29);
  EXPECT_EQ(x.observed_in_flat, std::vector<std::size_t>{0});
  ASSERT_EQ(x.notes.size(), 1u);
  EXPECT_EQ(x.notes[0],
            "fully observed variable 'robot_0' starts uncertain: the flat model sees it only after the first step");
  EXPECT_LT((a.initial - b.initial).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_LT((a.R - b.R).cwiseAbs().maxCoeff(), 1e-9);
  int rows = 0;
  for (int act = 0; act < a.num_actions; ++act)
    for (int s = 0; s < a.num_states; ++s) {
      bool differs = false;
      for (int sn = 0; sn < a.num_states; ++sn)
        differs = differs || std::abs(a.T[std::size_t(act)].at(s, sn) - b.T[std::size_t(act)].at(s, sn)) > 1e-9;
      for (int o = 0; o < b.num_observations; ++o)
        EXPECT_NEAR(a.Z[std::size_t(act)].at(s, o * 29 + x.value_of(s, 0)), b.Z[std::size_t(act)].at(s, o), 1e-9);
      rows += differs;
    }
  EXPECT_EQ(rows, 16);
}

}  // namespace
}  // namespace aspectlab::pomdp
