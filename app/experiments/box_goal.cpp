// box-goal (Sec. 5.2.1): act until a goal program state holds (e.g. tag 4 seen); the goal POMDP
// solved by HSVI2, or any planner of the registry; success rate and mean steps.
#include "app/experiment_registry.hpp"
#include "app/experiments.hpp"
#include "app/model_source.hpp"
#include "app/policy_cache.hpp"
#include "app/worlds.hpp"
#include "core/experiment/recognition_experiment.hpp"
#include "core/plan/object_pomdp.hpp"
#include "core/plan/pomdp_planner.hpp"

namespace aspectlab::app {
namespace {

using nlohmann::json;

json run(const json& p, const ExperimentContext& ctx) {
  const std::string planner_name = p["planner"], world_name = p["world"], object_name = p["object"];
  const int trials = p["trials"];
  const std::uint64_t seed = p["seed"];
  const ResolvedModel resolved = resolve_model(p["model"], ctx.data_dir, ctx.store);
  const auto& model = resolved.model;
  const GoalSpec goal = parse_goal(*model, p["goal"]);
  const auto object = model->find_object(object_name);
  if (!object)
    throw ParameterError("object", "invalid_value", "model '" + model->name + "' has no object '" + object_name + "'");

  sim::SimOptions sim_options;
  sim_options.stop = ctx.stop;
  EpisodeConfig config;
  config.max_actions = p["max_actions"];
  config.goal = Reading{goal.program, goal.gamma};
  config.stop = ctx.stop;
  const std::optional<std::int64_t> experiment_id = begin_experiment(ctx, "box-goal", p);
  SequenceTally sequences;
  int reached = 0, done = 0;
  long steps_when_reached = 0;
  const int mine = ctx.shard ? ctx.shard->trials_of(trials) : trials;  // this run's trials
  const int every = std::max(1, mine / 10);
  RecordedTrials recorded(ctx, *model, [&](std::uint64_t s) {
    return batch_trial(experiment_id, resolved.id, model->name, planner_name, p, s);
  });
  TrialHooks hooks = recorded.hooks();
  hooks.present = [&](int) { return Presentation{.object = object}; };
  const auto record = hooks.end;
  hooks.end = [&](int i, const EpisodeResult& r) {
    if (r.goal_true) {  // observed, and really there: a false detection is not a success
      ++reached;
      steps_when_reached += r.actions;
    }
    sequences.add(r);
    record(i, r);
    if (++done % every == 0 || done == mine)
      ctx.progress({{"trials_done", done}, {"trials", mine}, {"success_rate", double(reached) / done}});
  };
  // One part per presentation region: the model's prior for it, its own policy (solved from it);
  // trial i runs on part i mod n.
  const std::vector<PresentationPart> parts = presentation_parts(p["presented"], model);
  std::vector<PartRig> rigs = part_rigs(parts, [&](const ObjectModel& view) {
    PartRig r;
    if (planner_name == "pomdp") {
      auto task = std::make_shared<const ObjectPomdp>(ObjectPomdp::goal(view, goal));
      auto policy = lab_policies(ctx, resolved.id)(view, *task);
      r.planner = std::make_unique<PomdpPlanner>(std::move(task), std::move(policy));
    } else {
      r.planner = make_planner(planner_name, view);
    }
    if (!r.planner) throw std::invalid_argument("unknown planner '" + planner_name + "'");
    r.filter = make_filter("bayes", view);
    r.world = make_world(world_name, view, ctx.data_dir, p["scene"], sim_options);
    return r;
  });
  run_trials(rig_of_trial(rigs), trials, seed, config, presented_hooks(hooks, parts));
  json out = {{"trials", done},
              {"reached", reached},
              {"steps_when_reached", steps_when_reached},
              {"success_rate", done ? double(reached) / done : 0.0},
              {"mean_steps", reached ? double(steps_when_reached) / reached : 0.0},
              {"goal", model->programs[goal.program].name + "=" + std::string(1, to_char(goal.gamma))},
              {"object", object_name},
              {"planner", planner_name},
              {"world", world_name},
              {"seed", seed},
              {"presented", p["presented"]},
              {"sequences", sequences.to_json(*model)}};
  finish_experiment(ctx, experiment_id, out);
  return out;
}

// Shards of one goal batch as the whole batch: successes and their steps added, rates again.
json merge(const std::vector<json>& shards) {
  json out = shards.front();
  int trials = 0, reached = 0;
  long steps = 0;
  json sequences = json::array();
  for (const json& s : shards) {
    trials += s.at("trials").get<int>();
    reached += s.at("reached").get<int>();
    steps += s.at("steps_when_reached").get<long>();
    for (const json& row : s.at("sequences")) sequences.push_back(row);
  }
  out["trials"] = trials;
  out["reached"] = reached;
  out["steps_when_reached"] = steps;
  out["success_rate"] = trials ? double(reached) / trials : 0.0;
  out["mean_steps"] = reached ? double(steps) / reached : 0.0;
  out["sequences"] = SequenceTally::merge_json(sequences);
  return out;
}

const ExperimentRegistration registration{{
    .name = "box-goal",
    .description = "uBot goal task (Sec. 5.2.1): act until a goal program state (e.g. tag 4 seen) holds; success rate",
    .parameters = {{.name = "goal",
                    .type = Parameter::Type::String,
                    .default_value = "tag4",
                    .description = "goal program state: PROGRAM[=+|-], tagK for TRACK-tagK"},
                   planner_parameter("pomdp"),
                   {.name = "object",
                    .type = Parameter::Type::String,
                    .default_value = "box1",
                    .description = "the object presented (the box that has the goal face)"},
                   trials_parameter(100, 1'000'000),
                   seed_parameter(),
                   integer_parameter("max_actions", 30, "action budget per trial", 1, 1000),
                   model_parameter("two-boxes"),
                   world_parameter(),
                   scene_parameter("two-boxes"),
                   presented_parameter("far,near")},
    .run = run,
    .print =
        [](const json& r) {
          return format(
                     "box-goal  planner %s  goal %s  object %s  trials %d\nsuccess rate  %.3f\nmean steps    %.2f "
                     "(successful "
                     "trials)\n",
                     r["planner"].get<std::string>().c_str(), r["goal"].get<std::string>().c_str(),
                     r["object"].get<std::string>().c_str(), r["trials"].get<int>(), r["success_rate"].get<double>(),
                     r["mean_steps"].get<double>()) +
                 sequences_text(r["sequences"]);
        },
    .progress_line =
        [](const json& p) {
          return format("box-goal: trial %d/%d  success %.3f", p["trials_done"].get<int>(), p["trials"].get<int>(),
                        p["success_rate"].get<double>());
        },
    .merge = merge,
}};

}  // namespace
}  // namespace aspectlab::app
