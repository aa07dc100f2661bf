// mallet-lift (Figs. 3.4-3.5): Dexter lifts the mallet from both presentations (in reach, and
// with its handle out of reach) by planning on its ATG in the sim world.
#include "app/experiment_registry.hpp"
#include "app/experiments.hpp"
#include "app/model_source.hpp"
#include "app/worlds.hpp"
#include "core/experiment/recognition_experiment.hpp"
#include "core/plan/atg_planner.hpp"
#include "sim/sim_world.hpp"

namespace aspectlab::app {
namespace {

using nlohmann::json;

json run(const json& p, const ExperimentContext& ctx) {
  db::Store* store = ctx.store;
  const std::uint64_t seed = p["seed"];
  const ResolvedModel resolved = resolve_model(p["model"], ctx.data_dir, store);
  const auto& model = resolved.model;
  const auto lift = model->find_program("LIFT");
  if (!lift) throw std::invalid_argument("--model: '" + model->name + "' has no LIFT program");
  AtgPlanner planner(*model, *lift);
  sim::SimOptions sim_options;
  sim_options.stop = ctx.stop;
  sim::SimWorld world(shared_scene(ctx.data_dir, p["scene"]), *model, sim_options);
  auto filter = make_filter(p["filter"], *model);
  const auto model_id = resolved.id;
  std::optional<std::int64_t> experiment_id;
  json parameters = p;
  parameters["world"] = "sim";
  if (store) experiment_id = store->begin_experiment("mallet-lift", parameters);
  // Figs. 3.4 and 3.5: the mallet in reach, then with its handle out of reach.
  const std::vector<std::pair<std::string, Presentation>> presentations{
      {"in-reach", {.object = 0, .region = "in-reach", .orientation = 0}},
      {"handle-out-of-reach", {.object = 0, .region = "handle-out-of-reach", .orientation = 1}}};
  json runs = json::array();
  RecordedTrials recorded(store, *model, [&](std::uint64_t seed) {
    json trial_parameters = parameters;
    trial_parameters["presentation"] = presentations[runs.size()].first;
    return batch_trial(experiment_id, model_id, model->name, "atg", trial_parameters, seed);
  });
  TrialHooks hooks = recorded.hooks();
  hooks.present = [&](int i) { return presentations[std::size_t(i)].second; };
  const auto record = hooks.end;
  hooks.end = [&](int i, const EpisodeResult& r) {
    json plan = json::array();
    for (const std::size_t a : r.sequence) plan.push_back(model->programs[a].name);
    // Lifted: LIFT read '+' and the world agrees (the skill converged with the mallet off the table).
    const bool lifted = r.goal_reached && world.last_skill().name == "LIFT" &&
                        world.last_skill().state == control::ControllerState::Converged;
    runs.push_back({{"presentation", presentations[std::size_t(i)].first},
                    {"plan", plan},
                    {"lifted", lifted},
                    {"replans", planner.replans()},
                    {"believed_aspects", planner.believed()},
                    {"seed", trial_seed(seed, std::uint64_t(i))},
                    {"stop", to_string(r.reason)},
                    {"last_skill", world.last_skill().reason}});
    EpisodeResult scored = r;
    scored.goal_true = lifted;
    record(i, scored);
    ctx.progress({{"runs_done", i + 1},
                  {"runs", presentations.size()},
                  {"last", runs.back()["presentation"]},
                  {"plan", plan},
                  {"lifted", lifted}});
  };
  EpisodeConfig config;
  config.max_actions = 12;
  config.goal = Reading{*lift, Gamma::Plus};
  config.stop = ctx.stop;
  run_trials(world, planner, *filter, int(presentations.size()), seed, config, hooks);
  json out = {{"experiment", "mallet-lift"}, {"seed", seed}, {"runs", runs}};
  finish_experiment(store, experiment_id, out);
  return out;
}

std::string print(const json& out) {
  std::string s;
  for (const auto& r : out["runs"]) {
    s += format("%-20s plan:", r["presentation"].get<std::string>().c_str());
    for (const auto& a : r["plan"]) s += " " + a.get<std::string>();
    s += format("  -> %s (replans %d)\n", r["lifted"].get<bool>() ? "lifted" : "NOT lifted", r["replans"].get<int>());
  }
  return s;
}

const ExperimentRegistration registration{{
    .name = "mallet-lift",
    .description = "Dexter lifts the mallet from both presentations by planning on its ATG in the sim world (Figs. "
                   "3.4-3.5)",
    .parameters = {seed_parameter(), model_parameter("mallet", "; it needs a LIFT program"), scene_parameter("mallet"),
                   filter_parameter()},
    .run = run,
    .print = print,
    .progress_line =
        [](const json& run) {
          return format("mallet-lift: %s: %s -> %s", run["last"].get<std::string>().c_str(), run["plan"].dump().c_str(),
                        run["lifted"].get<bool>() ? "lifted" : "not lifted");
        },
}};

}  // namespace
}  // namespace aspectlab::app
