// The .pomdp files the tests read: the tiger problem written out here, so the tests that need
// only it run anywhere, and the shared benchmark set, whose directory tests/CMakeLists.txt finds
// at configure time (ASPECTLAB_POMDP_BENCHMARKS is empty when it found none; the tests that need
// the set then skip and say where to point it).
#pragma once
#include <filesystem>

#include "core/pomdp/pomdp.hpp"

namespace aspectlab::testing {

// The model without its names: what a file written with legal names must still say.
inline pomdp::Pomdp unnamed(pomdp::Pomdp m) {
  m.state_names.clear();
  m.action_names.clear();
  m.observation_names.clear();
  return m;
}

// Two rooms × a hidden lamp (on or off). "look" names the room and reads the lamp right 80% of
// the time; "move" swaps the rooms, keeps the lamp and sees nothing, so the room stays known by
// dead reckoning. State = room * 2 + lamp: blocks of 2 are the rooms.
inline constexpr const char* kRoomsPomdp = R"(discount: 0.9
values: reward
states: 4
actions: move look
observations: room0-on room0-off room1-on room1-off
start: 0.5 0.5 0 0
T: move : 0 : 2 1
T: move : 1 : 3 1
T: move : 2 : 0 1
T: move : 3 : 1 1
T: look
identity
O: move : * : room0-on 1
O: look : 0 : room0-on 0.8
O: look : 0 : room0-off 0.2
O: look : 1 : room0-on 0.2
O: look : 1 : room0-off 0.8
O: look : 2 : room1-on 0.8
O: look : 2 : room1-off 0.2
O: look : 3 : room1-on 0.2
O: look : 3 : room1-off 0.8
R: look : 1 : * : * 1
)";

// Cassandra's tiger problem, by names, with matrix, identity and uniform forms.
inline constexpr const char* kTigerPomdp = R"(# the tiger problem
discount: 0.95
values: reward
states: tiger-left tiger-right
actions: listen open-left open-right
observations: tiger-left tiger-right
start: 0.5 0.5
T:listen
identity
T:open-left
uniform
T:open-right
uniform
O:listen
0.85 0.15
0.15 0.85
O:open-left
uniform
O:open-right
uniform
R:listen : * : * : * -1
R:open-left : tiger-left : * : * -100
R:open-left : tiger-right : * : * 10
R:open-right : tiger-left : * : * 10
R:open-right : tiger-right : * : * -100
)";

// A POMDPX document around the given <Variable> content and function sections.
inline std::string pomdpx_document(const std::string& variables, const std::string& functions,
                                   const std::string& discount = "0.9") {
  return "<?xml version='1.0'?>\n<pomdpx version='1.0'>\n<Discount>" + discount + "</Discount>\n<Variable>\n" +
         variables + "</Variable>\n" + functions + "</pomdpx>\n";
}

// Two state variables (a door, fully observed, and a light), one noisy sensor, two actions.
inline const std::string kDoorLightVariables =
    R"(<StateVar vnamePrev="door_0" vnameCurr="door_1" fullyObs="true"><ValueEnum>shut open</ValueEnum></StateVar>
<StateVar vnamePrev="light_0" vnameCurr="light_1"><NumValues>3</NumValues></StateVar>
<ObsVar vname="seen"><ValueEnum>dark bright</ValueEnum></ObsVar>
<ActionVar vname="act"><ValueEnum>wait push</ValueEnum></ActionVar>
<RewardVar vname="r"/>
)";

inline const std::string kDoorLightFunctions = R"(<InitialStateBelief>
<CondProb><Var>door_0</Var><Parent>null</Parent><Parameter type="TBL"><Entry><Instance>-</Instance><ProbTable>1 0</ProbTable></Entry></Parameter></CondProb>
<CondProb><Var>light_0</Var><Parent>null</Parent><Parameter><Entry><Instance>-</Instance><ProbTable>uniform</ProbTable></Entry></Parameter></CondProb>
</InitialStateBelief>
<StateTransitionFunction>
<CondProb><Var>door_1</Var><Parent>act door_0</Parent><Parameter type="TBL">
<Entry><Instance>wait - -</Instance><ProbTable>identity</ProbTable></Entry>
<Entry><Instance>push * -</Instance><ProbTable>0.2 0.8</ProbTable></Entry>
<Entry><Instance>push open open</Instance><ProbTable>1</ProbTable></Entry>
<Entry><Instance>push open shut</Instance><ProbTable>0</ProbTable></Entry>
</Parameter></CondProb>
<CondProb><Var>light_1</Var><Parent>light_0</Parent><Parameter><Entry><Instance>- -</Instance><ProbTable>identity</ProbTable></Entry></Parameter></CondProb>
</StateTransitionFunction>
<ObsFunction>
<CondProb><Var>seen</Var><Parent>act light_1</Parent><Parameter>
<Entry><Instance>* - -</Instance><ProbTable>0.9 0.1 0.5 0.5 0.1 0.9</ProbTable></Entry>
</Parameter></CondProb>
</ObsFunction>
<RewardFunction>
<Func><Var>r</Var><Parent>act</Parent><Parameter><Entry><Instance>push</Instance><ValueTable>-1</ValueTable></Entry></Parameter></Func>
<Func><Var>r</Var><Parent>door_1 light_0</Parent><Parameter><Entry><Instance>open s2</Instance><ValueTable>10</ValueTable></Entry></Parameter></Func>
</RewardFunction>
)";

inline std::filesystem::path pomdp_benchmarks() { return ASPECTLAB_POMDP_BENCHMARKS; }

inline std::filesystem::path pomdpx_benchmarks() { return pomdp_benchmarks().parent_path() / "pomdpx"; }

inline bool have_pomdp_benchmarks() {
  return !pomdp_benchmarks().empty() && std::filesystem::is_directory(pomdp_benchmarks());
}

}  // namespace aspectlab::testing

// In a test body: skip, saying why, when the shared benchmark files were not found.
#define ASPECTLAB_NEEDS_POMDP_BENCHMARKS()                                                              \
  if (!::aspectlab::testing::have_pomdp_benchmarks())                                                   \
  GTEST_SKIP() << "the shared POMDP benchmarks were not found at configure time: set ASPECTLAB_SHARED " \
                  "to the directory holding benchmarks/pomdp and configure again"
