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

inline std::filesystem::path pomdp_benchmarks() { return ASPECTLAB_POMDP_BENCHMARKS; }

inline bool have_pomdp_benchmarks() {
  return !pomdp_benchmarks().empty() && std::filesystem::is_directory(pomdp_benchmarks());
}

}  // namespace aspectlab::testing

// In a test body: skip, saying why, when the shared benchmark files were not found.
#define ASPECTLAB_NEEDS_POMDP_BENCHMARKS()                                                              \
  if (!::aspectlab::testing::have_pomdp_benchmarks())                                                   \
  GTEST_SKIP() << "the shared POMDP benchmarks were not found at configure time: set ASPECTLAB_SHARED " \
                  "to the directory holding benchmarks/pomdp and configure again"
