// visual-recognition (Sec. 3.3.1, Table 3.1): Dexter is shown one of four objects (crimper, mallet,
// hammer, toy; balanced, poses from the seed) and recognises it with a model learned from its own
// exploration (`aspectlab learn --scene four-objects`). Each trial is run twice on the same
// presentation: with visual programs only (the robot looks, it cannot touch) and with manual
// programs allowed, the MI planner (Sec. 4.2) choosing either way: a confusion matrix per condition.
#include "app/experiment_registry.hpp"

#include "app/experiments.hpp"
#include "app/model_source.hpp"
#include "app/worlds.hpp"
#include "core/experiment/recognition_experiment.hpp"
#include "core/plan/mi_planner.hpp"
#include "core/plan/planner_registry.hpp"
#include "sim/sim_world.hpp"

namespace aspectlab::app {
namespace {

using nlohmann::json;

json run(const json& p, const ExperimentContext& ctx) {
  db::Store* store = ctx.store;
  const int trials = p["trials"];
  const std::uint64_t seed = p["seed"];
  const ResolvedModel resolved = resolve_model(p["model"], ctx.data_dir, store);
  const ObjectModel& model = *resolved.model;
  auto filter = make_filter(p["filter"], model);
  sim::SimOptions sim_options;
  sim_options.stop = ctx.stop;
  sim::SimWorld world(shared_scene(ctx.data_dir, p["scene"]), model, sim_options);

  std::vector<bool> visual(model.num_actions());
  for (std::size_t a = 0; a < model.num_actions(); ++a) visual[a] = model.programs[a].kind == ProgramKind::Visual;
  if (std::find(visual.begin(), visual.end(), true) == visual.end())
    throw std::invalid_argument("--model: '" + model.name + "' has no visual program");

  json parameters = p;
  parameters["world"] = "sim";
  std::optional<std::int64_t> experiment_id;
  if (store) experiment_id = store->begin_experiment("visual-recognition", parameters);

  struct Condition {
    std::string name;
    std::vector<bool> allowed;
    int budget;
  };
  const std::vector<Condition> conditions{
      {"visual", visual, p["visual_actions"].get<int>()},
      {"manual", std::vector<bool>(model.num_actions(), true), p["manual_actions"].get<int>()}};
  json out = {{"experiment", "visual-recognition"}, {"seed", seed}, {"model", model.name}, {"trials", trials}};
  if (resolved.id) out["model_id"] = *resolved.id;
  json programs = json::object();
  for (const auto& p : model.programs) programs[p.name] = std::string(to_string(p.kind));
  out["programs"] = programs;

  for (const Condition& c : conditions) {
    if (ctx.stop.should_stop()) break;  // cancelled: no trial of the next condition starts
    MiPlanner planner(model, InformationTarget::Object, c.allowed, lab_mi_lookahead());  // as the registry's "mi"
    EpisodeConfig config;
    config.max_actions = c.budget;
    config.recognition_threshold = p["threshold"].get<double>();
    config.stop = ctx.stop;
    json trial_parameters = parameters;
    trial_parameters["condition"] = c.name;

    RecordedTrials recorded(
        store, model,
        [&](std::uint64_t seed) {
          return batch_trial(experiment_id, resolved.id, model.name, "mi", trial_parameters, seed);
        },
        [&](int i, const RecognitionSummary& so_far) {
          if ((i + 1) % 10 == 0 || i + 1 == trials)
            ctx.progress({{"condition", c.name},
                          {"trials_done", i + 1},
                          {"trials", trials},
                          {"accuracy", so_far.accuracy()},
                          {"mean_actions", so_far.mean_actions()}});
        });
    TrialHooks hooks = recorded.hooks();
    // Balanced, as in Table 3.1 (35 presentations of each object in 140), the pose from the seed.
    hooks.present = [&](int i) { return Presentation{std::size_t(i) % model.num_objects(), std::nullopt}; };
    // Table 3.1's inference (Sec. 3.3.1: "using the observation to infer the object"): the most
    // probable object once the robot has looked, a tie where two share the top mass. Reported
    // beside the thresholded decision, never in place of it.
    std::vector<std::vector<int>> most_probable(model.num_objects(), std::vector<int>(model.num_objects() + 1, 0));
    const auto end = hooks.end;
    hooks.end = [&](int i, const EpisodeResult& r) {
      if (end) end(i, r);
      const Eigen::VectorXd p = filter->belief().objects();
      Eigen::Index top = 0;
      const double best = p.maxCoeff(&top);
      int at_top = 0;
      for (Eigen::Index o = 0; o < p.size(); ++o) at_top += best - p[o] < 1e-9;
      ++most_probable[r.truth][at_top > 1 ? model.num_objects() : std::size_t(top)];
    };
    const RecognitionSummary s = run_recognition_trials(model, world, planner, *filter, trials, seed, config, hooks);
    out[c.name] = s.to_json(model);
    json confusion = json::object();
    int right = 0, total = 0;
    for (std::size_t t = 0; t < model.num_objects(); ++t) {
      json row = json::object();
      for (std::size_t o = 0; o < model.num_objects(); ++o) row[model.objects[o].name] = most_probable[t][o];
      row["undecided"] = most_probable[t][model.num_objects()];  // a tie at the top
      confusion[model.objects[t].name] = row;
      right += most_probable[t][t];
      for (int n : most_probable[t]) total += n;
    }
    const auto ci = wilson_interval(right, total);
    out[c.name]["most_probable"] = {
        {"confusion", confusion}, {"accuracy", total ? double(right) / total : 0.0}, {"accuracy_ci95", {ci[0], ci[1]}}};
    out[c.name]["actions_allowed"] = c.name == "visual" ? "visual programs only" : "visual and manual programs";
  }
  finish_experiment(store, experiment_id, out);
  return out;
}

std::string print(const json& out) {
  std::string s;
  for (const char* c : {"visual", "manual"}) {
    const json& r = out[c];
    s += format("%s (%s): mean actions %.2f; rows truth, columns recognised\n", c,
                r["actions_allowed"].get<std::string>().c_str(), r["mean_actions"].get<double>());
    s += scoring_text(r);
    s += confusion_table(r["confusion"]);
    s += format("the most probable object at the end (Table 3.1's inference; a tie apart): accuracy %.3f\n",
                r["most_probable"]["accuracy"].get<double>());
    s += confusion_table(r["most_probable"]["confusion"]) + "\n";
  }
  return s;
}

const ExperimentRegistration registration{{
    .name = "visual-recognition",
    .description = "Dexter recognises four objects with a learned model, by looking only and with manual actions "
                   "allowed (Table 3.1)",
    .parameters = {trials_parameter(140, 100'000, "presentations per condition (balanced over the objects)"),
                   seed_parameter(), model_parameter("four-objects"), scene_parameter("four-objects"),
                   integer_parameter("visual_actions", 3, "action budget with visual programs only", 0, 100),
                   integer_parameter("manual_actions", 10, "action budget with manual programs allowed", 0, 100),
                   threshold_parameter(), filter_parameter()},
    .run = run,
    .print = print,
    .progress_line =
        [](const json& p) {
          return format("visual-recognition: %s: trial %d/%d  accuracy %.3f  mean actions %.2f",
                        p["condition"].get<std::string>().c_str(), p["trials_done"].get<int>(), p["trials"].get<int>(),
                        p["accuracy"].get<double>(), p["mean_actions"].get<double>());
        },
}};

}  // namespace
}  // namespace aspectlab::app
