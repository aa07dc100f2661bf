// One recognition episode: the loop of docs/architecture.md —
//   reset → observe → (update belief → select → execute)* → recognise
// stopping when max_o bel(o) reaches the threshold (or, for a planner that decides recognition
// itself, when it recognises), when the goal is observed, when the planner has nothing left to
// do, when the action budget is spent, or when the termination condition trips (cancel,
// deadline). Each step goes to the event sink as it happens. This is the only place a trial
// steps: recognition, goal, ATG and exploration tasks differ in planner and stop rule only.
#pragma once
#include <cstdint>
#include <vector>

#include "core/belief/belief_filter.hpp"
#include "core/plan/planner.hpp"
#include "core/task/event_sink.hpp"
#include "core/util/termination.hpp"
#include "core/world/world.hpp"

namespace aspectlab {

struct EpisodeConfig {
  double recognition_threshold = 0.99;
  int max_actions = 20;
  Termination stop;             // cancel and deadline, checked before every action
  std::optional<Reading> goal;  // stop once an observation contains this reading (Sec. 5.2.1)
};

enum class StopReason { Recognized, GoalReached, PlannerDone, BudgetSpent, Cancelled, Deadline };
std::string_view to_string(StopReason r);

struct EpisodeResult {
  std::size_t truth = 0;
  std::size_t recognized = 0;  // the object named, or (undecided) the most probable one at the end
  double confidence = 0;       // bel(recognized) at the end
  // Decided: the belief reached the threshold, or the planner named the object (RECOGNIZE). A
  // trial that spent its budget is undecided, however its belief leans: never counted correct.
  bool decided = false;
  bool correct = false;  // decided, and the object named is the one shown
  int actions = 0;
  std::vector<std::size_t> sequence;  // the actions executed, in order (`actions` of them)
  bool named_by_planner = false;      // decided by the planner's RECOGNIZE, not the threshold
  StopReason reason = StopReason::BudgetSpent;
  bool goal_reached = false;  // the goal was observed (what stops the episode)
  bool goal_true = false;     // and the world really showed it then (for scoring)
};

EpisodeResult run_episode(World& world, BeliefFilter& filter, Planner& planner, EventSink& sink,
                          const Presentation& presentation, std::uint64_t seed, const EpisodeConfig& config);

// The step record of the filter's belief now (index, belief, entropies, the world's true aspect).
Step make_step(int index, const BeliefFilter& filter, const World& world);

}  // namespace aspectlab
