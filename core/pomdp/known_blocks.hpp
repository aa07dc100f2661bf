// Whether a flat model factors into a part the agent always knows and a hidden part (mixed
// observability, a MOMDP: SARSOP's fully observed variables), found from the model alone.
// States are sorted into classes; the class stays known when b0 lies in one class and, from
// every state of a class, each action and observation lead into one class only (the next class
// is a function of the class, the action and the observation), so every reachable belief lies
// in one class. The solver's blocks (Pomdp::block_size) are classes of consecutive states.
#pragma once
#include <optional>
#include <vector>

#include "core/pomdp/pomdp.hpp"

namespace aspectlab::pomdp {

// class_of[s]: the class of state s (any integers).
bool classes_stay_known(const Pomdp& m, const std::vector<int>& class_of);

// The smallest M below the number of states that divides it and whose blocks of M consecutive
// states stay known; nothing when there is none (the model does not factor so).
std::optional<int> known_block_size(const Pomdp& m);

}  // namespace aspectlab::pomdp
