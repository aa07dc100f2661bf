// grasp-and-place (Sec. 3.3.2, Figs. 3.10-3.11): Dexter grasps the mallet and places it on the
// goal region by planning on its ATG in the sim world (app/atg_goal.hpp), over trials that
// alternate the two presentations: in reach (Fig. 3.10: GRASP, PLACE) and with the handle out
// of reach (Fig. 3.11: the head grasped and pulled nearer before the handle is grasped).
#include "app/atg_goal.hpp"
#include "app/experiments.hpp"

namespace aspectlab::app {
namespace {

AtgGoalTask task(int trials) {
  AtgGoalTask t{"grasp-and-place", "PLACE", "placed", {}};
  for (int i = 0; i < trials; ++i)
    t.presentations.push_back(
        i % 2 == 0
            ? std::pair<std::string, Presentation>{"in-reach", {.object = 0, .region = "in-reach", .orientation = 0}}
            : std::pair<std::string, Presentation>{"handle-out-of-reach",
                                                   {.object = 0, .region = "handle-out-of-reach", .orientation = 1}});
  return t;
}

// Per presentation: how many runs placed the mallet.
void count_by_presentation(nlohmann::json& out) {
  nlohmann::json by = nlohmann::json::object();
  for (const auto& r : out["runs"]) {
    auto& row = by[r["presentation"].get<std::string>()];
    if (row.is_null()) row = {{"runs", 0}, {"placed", 0}};
    row["runs"] = row["runs"].get<int>() + 1;
    row["placed"] = row["placed"].get<int>() + (r["placed"].get<bool>() ? 1 : 0);
  }
  out["by_presentation"] = by;
}

nlohmann::json run(const nlohmann::json& p, const ExperimentContext& ctx) {
  nlohmann::json out = run_atg_goal(task(p["trials"]), p, ctx);
  count_by_presentation(out);
  return out;
}

nlohmann::json merge(const std::vector<nlohmann::json>& shards) {
  nlohmann::json out = merge_atg_goal(shards);
  count_by_presentation(out);
  return out;
}

std::string print(const nlohmann::json& out) {
  std::string s = print_atg_goal(task(int(out["runs"].size())), out);
  for (const auto& [name, row] : out["by_presentation"].items())
    s += format("%-20s placed %d of %d\n", name.c_str(), row["placed"].get<int>(), row["runs"].get<int>());
  return s;
}

const ExperimentRegistration registration{{
    .name = "grasp-and-place",
    .description = "Dexter grasps the mallet and places it on the goal by planning on its ATG in the sim world, "
                   "in reach and with the handle out of reach (Sec. 3.3.2, Figs. 3.10-3.11)",
    .parameters = {seed_parameter(), integer_parameter("trials", 10, "runs, alternating the two presentations", 1, 100),
                   model_parameter("mallet", "; it needs a PLACE program"), scene_parameter("mallet"),
                   filter_parameter()},
    .run = run,
    .print = print,
    .progress_line = [](const nlohmann::json& run) { return atg_goal_progress_line(task(1), run); },
    .merge = merge,
}};

}  // namespace
}  // namespace aspectlab::app
