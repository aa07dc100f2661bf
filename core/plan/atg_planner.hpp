// Planning on the Aspect Transition Graph when the aspect is observed (Sec. 3.2): the most
// probable path from the current aspect to one that satisfies the goal (max Π P(x'|x,a), i.e.
// the shortest path under -log P, by Dijkstra), executed edge by edge and replanned from the
// aspect actually observed whenever an edge fails (Fig. 3.5: the handle out of reach).
#pragma once
#include <functional>
#include <optional>
#include <vector>

#include "core/model/atg.hpp"

namespace aspectlab {

struct AtgPlan {
  std::vector<std::size_t> actions;
  std::vector<std::size_t> aspects;  // the aspect expected after each action
  double probability = 1;            // of every edge going as planned
};

std::optional<AtgPlan> most_probable_path(const Atg& g, std::size_t from, const std::function<bool(std::size_t)>& goal);

struct AtgRun {
  std::vector<std::size_t> executed;  // actions, in order
  bool reached = false;
  int replans = 0;
};

// Runs plans until the goal holds, no plan is left, or `max_actions` pass. `act` executes an
// action in the world and returns the aspect observed after it.
AtgRun run_atg_plan(const Atg& g, std::size_t start, const std::function<bool(std::size_t)>& goal,
                    const std::function<std::size_t(std::size_t action)>& act, int max_actions = 20);

}  // namespace aspectlab
