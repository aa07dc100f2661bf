#include "server/visual_recognition.hpp"

#include <cstdio>
#include <iostream>
#include <memory>

#include "core/experiment/recognition_experiment.hpp"
#include "core/plan/mi_planner.hpp"
#include "server/experiments.hpp"
#include "server/model_source.hpp"
#include "server/worlds.hpp"
#include "sim/sim_world.hpp"

namespace aspectlab::server {

using nlohmann::json;

json visual_recognition_experiment(const VisualRecognitionOptions& o, db::Store* store,
                                   const std::function<void(const json&)>& progress) {
  const ResolvedModel resolved = resolve_model(o.model, o.data_dir, store);
  const ObjectModel& model = *resolved.model;
  auto filter = make_filter(o.filter, model);
  if (!filter) throw std::invalid_argument("unknown filter '" + o.filter + "'");
  sim::SimOptions sim_options;
  sim_options.stop = o.stop;
  sim::SimWorld world(sim::load_scene(scene_file(o.data_dir, o.scene)), model, sim_options);

  std::vector<bool> visual(model.num_actions());
  for (std::size_t a = 0; a < model.num_actions(); ++a) visual[a] = model.programs[a].kind == ProgramKind::Visual;
  if (std::find(visual.begin(), visual.end(), true) == visual.end())
    throw std::invalid_argument("--model: '" + model.name + "' has no visual program");

  const json parameters = {{"trials", o.trials},
                           {"seed", o.seed},
                           {"model", o.model},
                           {"scene", o.scene},
                           {"visual_actions", o.visual_actions},
                           {"manual_actions", o.manual_actions},
                           {"threshold", o.threshold},
                           {"filter", o.filter},
                           {"world", "sim"}};
  std::optional<std::int64_t> experiment_id;
  if (store) experiment_id = store->begin_experiment("visual-recognition", parameters);

  struct Condition {
    std::string name;
    std::vector<bool> allowed;
    int budget;
  };
  const std::vector<Condition> conditions{{"visual", visual, o.visual_actions},
                                          {"manual", std::vector<bool>(model.num_actions(), true), o.manual_actions}};
  json out = {{"experiment", "visual-recognition"}, {"seed", o.seed}, {"model", model.name}, {"trials", o.trials}};
  if (resolved.id) out["model_id"] = *resolved.id;
  json programs = json::object();
  for (const auto& p : model.programs) programs[p.name] = std::string(to_string(p.kind));
  out["programs"] = programs;

  for (const Condition& c : conditions) {
    MiPlanner planner(model, InformationTarget::Object, c.allowed);
    EpisodeConfig config;
    config.max_actions = c.budget;
    config.recognition_threshold = o.threshold;
    config.stop = o.stop;
    json trial_parameters = parameters;
    trial_parameters["condition"] = c.name;

    RecordedTrials recorded(
        store, model,
        [&](std::uint64_t seed) {
          return batch_trial(experiment_id, resolved.id, model.name, "mi", trial_parameters, seed);
        },
        [&](int i, const RecognitionSummary& so_far) {
          if (progress && ((i + 1) % 10 == 0 || i + 1 == o.trials))
            progress({{"condition", c.name},
                      {"trials_done", i + 1},
                      {"trials", o.trials},
                      {"accuracy", so_far.accuracy()},
                      {"mean_actions", so_far.mean_actions()}});
        });
    TrialHooks hooks = recorded.hooks();
    // Balanced, as in Table 3.1 (35 presentations of each object in 140), the pose from the seed.
    hooks.present = [&](int i) { return Presentation{std::size_t(i) % model.num_objects(), std::nullopt}; };
    const RecognitionSummary s =
        run_recognition_trials(model, world, planner, *filter, o.trials, o.seed, config, hooks);
    out[c.name] = s.to_json(model);
    out[c.name]["actions_allowed"] = c.name == "visual" ? "visual programs only" : "visual and manual programs";
  }
  finish_experiment(store, experiment_id, out);
  return out;
}

namespace {

void print_confusion(const json& summary) {
  const json& conf = summary["confusion"];
  std::printf("%-10s", "truth");
  for (const auto& [name, _] : conf.begin().value().items()) std::printf("%9s", name.c_str());
  std::printf("\n");
  for (const auto& [truth, row] : conf.items()) {
    std::printf("%-10s", truth.c_str());
    for (const auto& [_, n] : row.items()) std::printf("%9d", n.get<int>());
    std::printf("\n");
  }
}

}  // namespace

int run_visual_recognition(const VisualRecognitionOptions& o) {
  const std::unique_ptr<db::Store> store = open_store(o.db);
  const json out = visual_recognition_experiment(o, store.get(), [](const json& p) {
    std::fprintf(stderr, "visual-recognition: %s: trial %d/%d  accuracy %.3f  mean actions %.2f\n",
                 p["condition"].get<std::string>().c_str(), p["trials_done"].get<int>(), p["trials"].get<int>(),
                 p["accuracy"].get<double>(), p["mean_actions"].get<double>());
  });
  if (o.json) {
    std::cout << out.dump() << '\n';
    return 0;
  }
  for (const char* c : {"visual", "manual"}) {
    const json& s = out[c];
    std::printf("%s (%s): accuracy %.3f, mean actions %.2f; rows truth, columns recognised\n", c,
                s["actions_allowed"].get<std::string>().c_str(), s["accuracy"].get<double>(),
                s["mean_actions"].get<double>());
    print_confusion(s);
    std::printf("\n");
  }
  return 0;
}

}  // namespace aspectlab::server
