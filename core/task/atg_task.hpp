// A goal task planned on the Aspect Transition Graph (Sec. 3.2, Figs. 3.4-3.5): the aspect is
// taken as observed — the filter's most probable aspect after each observation — and the most
// probable path to an aspect that affords the goal program is executed edge by edge, replanned
// whenever the aspect observed is not the one the edge led to; then the goal program runs. The
// world is reset by the caller (a presentation may need more than World::reset offers).
#pragma once
#include <string>
#include <vector>

#include "core/belief/belief_filter.hpp"
#include "core/model/atg.hpp"
#include "core/task/event_sink.hpp"
#include "core/world/world.hpp"

namespace aspectlab {

struct AtgTaskResult {
  std::vector<std::size_t> executed;  // every action run, the goal program last
  std::vector<std::string> believed;  // the aspect taken as observed before each action
  int replans = 0;
  bool goal_observed = false;  // the goal program read '+' when it ran
  bool goal_true = false;      // and the world says so (true_state), where it can
};

AtgTaskResult run_atg_task(World& world, BeliefFilter& filter, const ObjectModel& model, const Atg& atg,
                           std::size_t goal_program, EventSink& sink, int max_actions = 12);

}  // namespace aspectlab
