// What a skill run in the world returns (Sec. 2.3.3, Ch. 3): the controller state p over the
// run and at its end (Eq. 2.4), from which the program state γ follows (Eq. 3.1), and why it
// ended so. A skill reports '1' only when the world shows the effect.
#pragma once
#include <string>
#include <vector>

#include "core/control/controller_state.hpp"

namespace aspectlab::sim {

struct SkillResult {
  std::string name;  // the program that ran (SimWorld sets it)
  control::ControllerState state = control::ControllerState::Unknown;
  std::string trajectory;  // p after each control period: a string of X - 0 1
  double duration_s = 0;   // simulated time
  std::string reason;      // one line for traces: what the world showed
  Gamma gamma() const { return control::gamma_of(state); }
  // The state it ended in and why, in one place for every way a skill can end.
  SkillResult& ended(control::ControllerState p, std::string why) {
    state = p;
    reason = std::move(why);
    return *this;
  }
};

}  // namespace aspectlab::sim
