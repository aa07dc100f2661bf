// Chapter 3's goal tasks in the sim world (Figs. 3.4-3.5 lift the mallet, Figs. 3.10-3.11 grasp it
// and place it on a goal): Dexter plans on the model's ATG (core/plan/atg_planner.hpp) for an
// aspect that affords the goal program, acts, replans on what it sees, and runs the goal
// program. A run succeeds only when the goal program read '+' and its skill converged in the
// world. mallet-lift and grasp-and-place are this with a different goal and presentations.
#pragma once
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "app/experiment_registry.hpp"
#include "core/world/world.hpp"

namespace aspectlab::app {

struct AtgGoalTask {
  std::string experiment;                                           // "mallet-lift"
  std::string goal_program;                                         // "LIFT": the model must have it
  std::string success;                                              // the run's field that says it succeeded: "lifted"
  std::vector<std::pair<std::string, Presentation>> presentations;  // one run each, named
};

// Expects the parameters seed, model, scene and filter. Returns {"experiment", "seed", "runs": [...]},
// each run with its place ("trial"); with a shard in ctx, the shard's runs only.
nlohmann::json run_atg_goal(const AtgGoalTask& task, const nlohmann::json& p, const ExperimentContext& ctx);
// The shards' findings as the whole batch's: every run, in the order of their places.
nlohmann::json merge_atg_goal(const std::vector<nlohmann::json>& shards);
std::string print_atg_goal(const AtgGoalTask& task, const nlohmann::json& out);
std::string atg_goal_progress_line(const AtgGoalTask& task, const nlohmann::json& progress);

}  // namespace aspectlab::app
