// box-recognition (Sec. 4.4.1, 5.2.2): the uBot tells its two boxes apart, on the model world or
// in the sim, by a planner of the registry; accuracy, mean actions and a confusion matrix.
#include "app/experiment_registry.hpp"
#include "app/experiments.hpp"
#include "app/model_source.hpp"
#include "app/policy_cache.hpp"
#include "app/worlds.hpp"
#include "core/experiment/recognition_experiment.hpp"

namespace aspectlab::app {
namespace {

using nlohmann::json;

json run(const json& p, const ExperimentContext& ctx) {
  const std::string planner = p["planner"], filter = p["filter"], world_name = p["world"];
  const int trials = p["trials"];
  const std::uint64_t seed = p["seed"];
  const ResolvedModel resolved = resolve_model(p["model"], ctx.data_dir, ctx.store);
  const auto& model = resolved.model;
  std::optional<std::int64_t> experiment_id;
  experiment_id = begin_experiment(ctx, "box-recognition", p);

  const int mine = ctx.shard ? ctx.shard->trials_of(trials) : trials;  // this run's trials
  const int every = std::max(1, mine / 10);
  RecordedTrials recorded(
      ctx, *model, [&](std::uint64_t s) { return batch_trial(experiment_id, resolved.id, model->name, planner, p, s); },
      [&](int, const RecognitionSummary& so_far) {
        if (so_far.trials % every == 0 || so_far.trials == mine)
          ctx.progress({{"trials_done", so_far.trials},
                        {"trials", mine},
                        {"accuracy", so_far.accuracy()},
                        {"mean_actions", so_far.mean_actions()}});
      });
  EpisodeConfig config;
  config.max_actions = p["max_actions"];
  config.recognition_threshold = p["threshold"];
  config.stop = ctx.stop;
  sim::SimOptions sim_options;
  sim_options.stop = ctx.stop;
  // One part per presentation region, each with the model's prior for it: its world, planner
  // and filter made from that model; trial i runs on part i mod n.
  const std::vector<PresentationPart> parts = presentation_parts(p["presented"], model);
  std::vector<PartRig> rigs = part_rigs(parts, [&](const ObjectModel& view) {
    PartRig r{make_world(world_name, view, ctx.data_dir, p["scene"], sim_options),
              make_planner(planner, view, lab_policies(ctx, resolved.id)), make_filter(filter, view)};
    if (!r.planner) throw std::invalid_argument("unknown planner '" + planner + "'");
    if (!r.filter) throw std::invalid_argument("unknown filter '" + filter + "'");
    return r;
  });
  const RecognitionSummary s = run_recognition_trials(*model, rig_of_trial(rigs), trials, seed, config,
                                                      presented_hooks(recorded.hooks(), parts));
  json out = s.to_json(*model);
  out["planner"] = planner;
  out["seed"] = seed;
  out["world"] = world_name;
  out["presented"] = p["presented"];
  finish_experiment(ctx, experiment_id, out);
  return out;
}

std::string print(const json& r) {
  std::string s = format("box-recognition  planner %s  trials %d  seed %llu\n", r["planner"].get<std::string>().c_str(),
                         r["trials"].get<int>(), (unsigned long long)r["seed"].get<std::uint64_t>());
  s += scoring_text(r) + format("mean actions  %g\n", r["mean_actions"].get<double>());
  if (const json& info = r["information"]; info.is_object())
    s += format("told nothing  %d of %d actions (< %g bits about the object), longest run %d\n",
                info["uninformative_actions"].get<int>(), info["actions"].get<int>(),
                info["threshold_bits"].get<double>(), info["longest_uninformative_run"].get<int>());
  return s + "confusion (rows: truth, columns: recognized)\n" + confusion_table(r["confusion"]) +
         sequences_text(r["sequences"]);
}

const ExperimentRegistration registration{{
    .name = "box-recognition",
    .description = "uBot two-box recognition (Sec. 4.4.1, 5.2.2) on the model or sim world: accuracy, mean actions, "
                   "confusion matrix",
    .parameters = {planner_parameter("mi"), filter_parameter(), trials_parameter(100, 1'000'000), seed_parameter(),
                   integer_parameter("max_actions", 20, "action budget per trial", 1, 1000), threshold_parameter(),
                   model_parameter("two-boxes"), world_parameter(), scene_parameter("two-boxes"),
                   presented_parameter("far")},
    .run = run,
    .print = print,
    .progress_line =
        [](const json& p) {
          return format("box-recognition: trial %d/%d  accuracy %.3f  mean actions %.2f", p["trials_done"].get<int>(),
                        p["trials"].get<int>(), p["accuracy"].get<double>(), p["mean_actions"].get<double>());
        },
    .merge = merge_recognition_findings,
}};

}  // namespace
}  // namespace aspectlab::app
