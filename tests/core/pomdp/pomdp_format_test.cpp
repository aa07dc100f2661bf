#include "core/pomdp/pomdp_format.hpp"

#include <filesystem>

#include <gtest/gtest.h>

#include "../../support/pomdp_files.hpp"

namespace aspectlab::pomdp {
namespace {

namespace fs = std::filesystem;

Pomdp parse(const std::string& text) { return parse_pomdp(text, "test.pomdp"); }

// What a broken file says: "test.pomdp:LINE:COL: ..." containing `part`.
std::string error_of(const std::string& text) {
  try {
    parse(text);
  } catch (const FormatError& e) { return e.what(); }
  return "(accepted)";
}

using testing::kTigerPomdp;
using testing::unnamed;

TEST(PomdpFormat, ReadsTigerWithNamesMatricesIdentityAndUniform) {
  const Pomdp m = parse(kTigerPomdp);
  EXPECT_EQ(m.num_states, 2);
  EXPECT_EQ(m.num_actions, 3);
  EXPECT_EQ(m.num_observations, 2);
  EXPECT_DOUBLE_EQ(m.discount, 0.95);
  EXPECT_EQ(m.action_names[1], "open-left");
  EXPECT_DOUBLE_EQ(m.T[0].at(0, 0), 1.0);
  EXPECT_DOUBLE_EQ(m.T[0].at(0, 1), 0.0);
  EXPECT_DOUBLE_EQ(m.T[1].at(1, 0), 0.5);
  EXPECT_DOUBLE_EQ(m.Z[0].at(1, 0), 0.15);
  EXPECT_DOUBLE_EQ(m.R(0, 1), -100);
  EXPECT_DOUBLE_EQ(m.R(1, 1), 10);
  EXPECT_DOUBLE_EQ(m.R(0, 0), -1);
  EXPECT_DOUBLE_EQ(m.initial[1], 0.5);
}

const char* kHead = "discount: 0.9\nvalues: reward\nstates: 3\nactions: a b\nobservations: 2\n";

TEST(PomdpFormat, CountsIndicesWildcardsAndLaterEntriesOverride) {
  const Pomdp m = parse(std::string(kHead) +
                        "T: * : * : * 0.5\n"  // every entry 0.5, then replaced by identity
                        "T: * identity\n"
                        "T: b : 2 : 0 0.25\nT: b : 2 : 2 0.75\n"  // override one row
                        "O: * : * : 0 1\n"
                        "O: b : 1 : 0 0.4\nO: b : 1 : 1 0.6\n"
                        "R: * : * : * : * 1\n"
                        "R: b : 2 : * : * -5\n");
  EXPECT_DOUBLE_EQ(m.T[0].at(1, 1), 1.0);
  EXPECT_DOUBLE_EQ(m.T[1].at(2, 0), 0.25);
  EXPECT_DOUBLE_EQ(m.T[1].at(2, 2), 0.75);
  EXPECT_DOUBLE_EQ(m.Z[1].at(1, 1), 0.6);
  EXPECT_DOUBLE_EQ(m.R(0, 0), 1);
  EXPECT_DOUBLE_EQ(m.R(2, 1), -5);
  EXPECT_NEAR(m.initial.sum(), 1.0, 1e-12);  // no start: uniform
}

TEST(PomdpFormat, RowFormsAndRewardsOnNextStateAndObservationAreFolded) {
  const Pomdp m = parse(std::string(kHead) +
                        "T: a : 0\n0.5 0.5 0\nT: a : 1\nuniform\nT: a : 2 : 2 1\nT: b identity\n"
                        "O: a\n1 0\n0 1\n0.5 0.5\nO: b uniform\n"
                        "R: a : * : 1 : * 10\n"  // reward for reaching state 1
                        "R: a : 0 : 0\n2 4\n");  // row over observations for s=0, s'=0
  // R(0,a) = 0.5 * (1*2 + 0*4) + 0.5 * 10 = 6
  EXPECT_NEAR(m.R(0, 0), 6.0, 1e-12);
  EXPECT_NEAR(m.R(1, 0), 10.0 / 3.0, 1e-12);
  EXPECT_NEAR(m.R(2, 0), 0.0, 1e-12);
}

TEST(PomdpFormat, CostsAreNegatedIntoRewards) {
  const Pomdp m = parse(
      "discount: 0.9\nvalues: cost\nstates: 1\nactions: 1\nobservations: 1\nT: * identity\nO: * uniform\nR: 0 : 0 : * "
      ": * 3\n");
  EXPECT_DOUBLE_EQ(m.R(0, 0), -3);
}

TEST(PomdpFormat, StartAsSingleStateIncludeAndExclude) {
  const std::string body = "T: * identity\nO: * uniform\n";
  const std::string head = "discount: 0.9\nvalues: reward\nstates: s0 s1 s2 s3\nactions: 1\nobservations: 1\n";
  EXPECT_DOUBLE_EQ(parse(head + "start: s2\n" + body).initial[2], 1.0);
  EXPECT_DOUBLE_EQ(parse(head + "start: 1\n" + body).initial[1], 1.0);
  const Pomdp inc = parse(head + "start include: s0 s3\n" + body);
  EXPECT_DOUBLE_EQ(inc.initial[0], 0.5);
  EXPECT_DOUBLE_EQ(inc.initial[3], 0.5);
  const Pomdp exc = parse(head + "start exclude: 1\n" + body);
  EXPECT_NEAR(exc.initial[0], 1.0 / 3, 1e-12);
  EXPECT_DOUBLE_EQ(exc.initial[1], 0.0);
  EXPECT_DOUBLE_EQ(parse(head + "start: uniform\n" + body).initial[3], 0.25);
}

TEST(PomdpFormat, EachErrorNamesFileLineAndColumn) {
  const std::string ok_tail = "T: * identity\nO: * uniform\n";
  struct Case {
    std::string text, expected;
  };
  const std::vector<Case> cases = {
      {std::string(kHead) + "T: c : 0 : 0 1\n", "test.pomdp:6:4: unknown action 'c'"},
      {std::string(kHead) + "T: a : 7 : 0 1\n", "test.pomdp:6:8: state index 7 is out of range [0, 2]"},
      {std::string(kHead) + "T: a : 0 : 0 -0.5\n", "test.pomdp:6:14: negative probability -0.5"},
      {std::string(kHead) + "T: * identity\nT: a : 0 : 1 0.5\nO: * uniform\n",
       "test.pomdp:7:14: T(. | 0, a) sums to 1.5, expected 1 (within 1e-5)"},
      {std::string(kHead) + "T: * identity\n", "O(. | 0, a) is never given"},
      {"values: reward\nstates: 2\nactions: 1\nobservations: 1\n" + ok_tail,
       "test.pomdp:7:1: missing 'discount:' section"},
      {"discount: 0.9\nvalues: rewards\n",
       "test.pomdp:2:9: expected 'reward' or 'cost' after 'values:', got 'rewards'"},
      {"discount: 0.9\nT: 0 identity\n", "test.pomdp:2:1: 'states:' must come before 'T'"},
      {"discount: 0.9\nstates: 2\nactions: 1\nobservations: 1\nstart: 0.5 0.25\n" + ok_tail,
       "test.pomdp:5:1: 'start:' sums to 0.750000, expected 1"},
      {"discount: 0.9\nstates: 3\nstart: 0.5 0.5\n", "'start:' needs 3 probabilities, got 2"},
      {"discount: 1.5\n", "test.pomdp:1:11: discount must be in [0, 1]"},
      {"discount 0.9\n", "test.pomdp:1:10: expected ':' after 'discount'"},
      {"hello: 1\n", "test.pomdp:1:1: expected a section"},
      {"discount: 0.9\nstates: a a\n", "test.pomdp:2:11: duplicate name 'a'"},
      {std::string(kHead) + "T: a : 0 : 0 one\n", "test.pomdp:6:14: expected a probability, got 'one'"},
      {std::string(kHead) + "O: a : 0 : 5 1\n", "observation index 5 is out of range [0, 1]"},
      {std::string(kHead) + "T: a\n1 0 0\n", "expected a probability"},
  };
  for (const Case& c : cases) EXPECT_NE(error_of(c.text).find(c.expected), std::string::npos) << error_of(c.text);
}

TEST(PomdpFormat, WritesWhatItReadsBack) {
  const Pomdp m = parse(kTigerPomdp);
  const Pomdp again = parse_pomdp(format_pomdp(m), "written.pomdp");
  EXPECT_EQ(unnamed(again), unnamed(m));
  EXPECT_EQ(again.state_names, m.state_names);
  EXPECT_EQ(again.action_names, m.action_names);
  // Tiger's observations share the states' names: written unique across the three lists.
  EXPECT_EQ(again.observation_names, (std::vector<std::string>{"tiger-left_2", "tiger-right_2"}));
}

// Names SARSOP refuses ('.', '+', a leading digit, one name for a state and an observation) are
// written legal and unique, each listed with its original; the model reads back the same.
TEST(PomdpFormat, WritesLegalUniqueNamesAndListsTheOriginals) {
  const Pomdp m = parse(
      "discount: 0.9\nvalues: reward\nstates: box1.far mallet x+y\nactions: 3x go\nobservations: mallet seen\n"
      "T: * identity\nO: * uniform\nR: go : box1.far : * : * 1\n");
  const std::string text = format_pomdp(m);
  EXPECT_NE(text.find("states: box1_far mallet x_y\n"), std::string::npos) << text;
  EXPECT_NE(text.find("actions: a_3x go\n"), std::string::npos) << text;
  EXPECT_NE(text.find("observations: mallet_2 seen\n"), std::string::npos) << text;
  EXPECT_NE(text.find("# state 0 'box1.far' is box1_far\n"), std::string::npos) << text;
  EXPECT_NE(text.find("# observation 0 'mallet' is mallet_2\n"), std::string::npos) << text;
  EXPECT_TRUE(is_cassandra_name("mallet_2"));
  EXPECT_FALSE(is_cassandra_name("box1.far"));
  EXPECT_FALSE(is_cassandra_name("3x"));
  EXPECT_FALSE(is_cassandra_name(""));
  const Pomdp back = parse_pomdp(text, "written.pomdp");
  EXPECT_EQ(back.state_names, (std::vector<std::string>{"box1_far", "mallet", "x_y"}));
  EXPECT_EQ(unnamed(back), unnamed(m));
}

TEST(PomdpFormat, TerminalStatesAreZeroRewardAbsorbing) {
  const Pomdp m = parse(
      "discount: 0.9\nstates: 2\nactions: 1\nobservations: 1\nT: 0 : 0 : 1 1\nT: 0 : 1 : 1 1\nO: * uniform\nR: 0 : 0 : "
      "* : * 1\n");
  EXPECT_EQ(m.terminal_states(), (std::vector<bool>{false, true}));
}

// Every shared benchmark file loads (or is refused with the right message) and round-trips.
TEST(PomdpFormat, EverySharedBenchmarkFileLoadsAndRoundTrips) {
  ASPECTLAB_NEEDS_POMDP_BENCHMARKS();
  int loaded = 0;
  for (const auto& e : fs::directory_iterator(testing::pomdp_benchmarks())) {
    const std::string ext = e.path().extension().string();
    if (ext != ".pomdp" && ext != ".POMDP") continue;
    const std::string name = e.path().filename().string();
    if (name == "cassandra_ejs4.POMDP") {
      try {
        load_pomdp(e.path());
        ADD_FAILURE() << "ejs4 has 'values: rewards' and must be refused";
      } catch (const FormatError& err) {
        EXPECT_NE(std::string(err.what()).find("expected 'reward' or 'cost' after 'values:', got 'rewards'"),
                  std::string::npos)
            << err.what();
      }
      continue;
    }
    SCOPED_TRACE(name);
    const Pomdp m = load_pomdp(e.path());
    EXPECT_GT(m.num_states, 0);
    const Pomdp back = parse_pomdp(format_pomdp(m), name + " (written)");
    EXPECT_TRUE(unnamed(back) == unnamed(m)) << name << " does not round-trip";
    ++loaded;
  }
  EXPECT_GE(loaded, 30);
}

}  // namespace
}  // namespace aspectlab::pomdp
