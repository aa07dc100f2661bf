// mallet-lift (Figs. 3.4-3.5): Dexter lifts the mallet from both presentations (in reach, and
// with its handle out of reach) by planning on its ATG in the sim world (app/atg_goal.hpp).
#include "app/atg_goal.hpp"
#include "app/experiments.hpp"

namespace aspectlab::app {
namespace {

// Figs. 3.4 and 3.5: the mallet in reach, then with its handle out of reach.
const AtgGoalTask kTask{"mallet-lift",
                        "LIFT",
                        "lifted",
                        {{"in-reach", {.object = 0, .region = "in-reach", .orientation = 0}},
                         {"handle-out-of-reach", {.object = 0, .region = "handle-out-of-reach", .orientation = 1}}}};

const ExperimentRegistration registration{{
    .name = "mallet-lift",
    .description = "Dexter lifts the mallet from both presentations by planning on its ATG in the sim world (Figs. "
                   "3.4-3.5)",
    .parameters = {seed_parameter(), model_parameter("mallet", "; it needs a LIFT program"), scene_parameter("mallet"),
                   filter_parameter()},
    .run = [](const nlohmann::json& p, const ExperimentContext& ctx) { return run_atg_goal(kTask, p, ctx); },
    .print = [](const nlohmann::json& out) { return print_atg_goal(kTask, out); },
    .progress_line = [](const nlohmann::json& run) { return atg_goal_progress_line(kTask, run); },
    .merge = merge_atg_goal,
}};

}  // namespace
}  // namespace aspectlab::app
