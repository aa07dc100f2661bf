#include "app/atg_goal.hpp"

#include <algorithm>

#include "app/experiments.hpp"
#include "app/model_source.hpp"
#include "app/worlds.hpp"
#include "core/experiment/recognition_experiment.hpp"
#include "core/plan/atg_planner.hpp"
#include "sim/sim_world.hpp"

namespace aspectlab::app {

using nlohmann::json;

json run_atg_goal(const AtgGoalTask& task, const json& p, const ExperimentContext& ctx) {
  const std::uint64_t seed = p["seed"];
  const ResolvedModel resolved = resolve_model(p["model"], ctx.data_dir, ctx.store);
  const auto& model = resolved.model;
  const auto goal = model->find_program(task.goal_program);
  if (!goal) throw std::invalid_argument("--model: '" + model->name + "' has no " + task.goal_program + " program");
  AtgPlanner planner(*model, *goal);
  sim::SimOptions sim_options;
  sim_options.stop = ctx.stop;
  sim::SimWorld world(shared_scene(ctx.data_dir, p["scene"]), *model, sim_options);
  auto filter = make_filter(p["filter"], *model);
  const auto model_id = resolved.id;
  json parameters = p;
  parameters["world"] = "sim";
  const std::optional<std::int64_t> experiment_id = begin_experiment(ctx, task.experiment, parameters);
  const auto& presentations = task.presentations;
  json runs = json::array();
  std::size_t trial = 0;  // the run under way (a shard runs some of them)
  RecordedTrials recorded(ctx, *model, [&](std::uint64_t seed) {
    json trial_parameters = parameters;
    trial_parameters["presentation"] = presentations[trial].first;
    return batch_trial(experiment_id, model_id, model->name, "atg", trial_parameters, seed);
  });
  TrialHooks hooks = recorded.hooks();
  const auto begin = hooks.begin;
  hooks.begin = [&, begin](int i, std::uint64_t s) -> EventSink& {
    trial = std::size_t(i);
    return begin(i, s);
  };
  hooks.present = [&](int i) { return presentations[std::size_t(i)].second; };
  const auto record = hooks.end;
  hooks.end = [&](int i, const EpisodeResult& r) {
    json plan = json::array();
    for (const std::size_t a : r.sequence) plan.push_back(model->programs[a].name);
    // The goal program read '+' and the world agrees (its skill converged).
    const bool succeeded = r.goal_reached && world.last_skill().name == task.goal_program &&
                           world.last_skill().state == control::ControllerState::Converged;
    runs.push_back({{"trial", i},
                    {"presentation", presentations[std::size_t(i)].first},
                    {"plan", plan},
                    {task.success, succeeded},
                    {"replans", planner.replans()},
                    {"believed_aspects", planner.believed()},
                    {"seed", trial_seed(seed, std::uint64_t(i))},
                    {"stop", to_string(r.reason)},
                    {"last_skill", world.last_skill().reason}});
    EpisodeResult scored = r;
    scored.goal_true = succeeded;
    record(i, scored);
    ctx.progress({{"runs_done", runs.size()},
                  {"runs", ctx.shard ? ctx.shard->trials_of(int(presentations.size())) : int(presentations.size())},
                  {"last", runs.back()["presentation"]},
                  {"plan", plan},
                  {task.success, succeeded}});
  };
  EpisodeConfig config;
  config.max_actions = 12;
  config.goal = Reading{*goal, Gamma::Plus};
  config.stop = ctx.stop;
  run_trials(world, planner, *filter, int(presentations.size()), seed, config, hooks);
  json out = {{"experiment", task.experiment}, {"seed", seed}, {"runs", runs}};
  finish_experiment(ctx, experiment_id, out);
  return out;
}

json merge_atg_goal(const std::vector<json>& shards) {
  json out = shards.front();
  std::vector<json> runs;
  for (const json& s : shards)
    for (const json& r : s.at("runs")) runs.push_back(r);
  std::stable_sort(runs.begin(), runs.end(),
                   [](const json& a, const json& b) { return a.at("trial").get<int>() < b.at("trial").get<int>(); });
  out["runs"] = runs;
  return out;
}

std::string print_atg_goal(const AtgGoalTask& task, const json& out) {
  std::string s;
  for (const auto& r : out["runs"]) {
    s += format("%-20s plan:", r["presentation"].get<std::string>().c_str());
    for (const auto& a : r["plan"]) s += " " + a.get<std::string>();
    s += format("  -> %s%s (replans %d)\n", r[task.success].get<bool>() ? "" : "NOT ", task.success.c_str(),
                r["replans"].get<int>());
  }
  return s;
}

std::string atg_goal_progress_line(const AtgGoalTask& task, const json& run) {
  return format("%s: %s: %s -> %s%s", task.experiment.c_str(), run["last"].get<std::string>().c_str(),
                run["plan"].dump().c_str(), run[task.success].get<bool>() ? "" : "not ", task.success.c_str());
}

}  // namespace aspectlab::app
