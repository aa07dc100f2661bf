#include "server/experiments.hpp"

#include <cstdio>
#include <iostream>
#include <memory>

#include "core/experiment/recognition_experiment.hpp"
#include "core/model/model_json.hpp"
#include "core/world/model_world.hpp"
#include "db/trial_recorder.hpp"
#include "server/catalog.hpp"

namespace aspectlab::server {

using nlohmann::json;

const std::vector<NamedEntry>& experiment_names() {
  static const std::vector<NamedEntry> names = {
      {"box-recognition",
       "uBot two-box recognition (Sec. 4.4.1) on the model world: accuracy, mean actions, confusion matrix"},
  };
  return names;
}

namespace {

class NullSink final : public EventSink {
 public:
  void on_step(const Step&) override {}
};

}  // namespace

int run_box_recognition(const BoxRecognitionOptions& o) {
  std::unique_ptr<db::Store> store;
  std::shared_ptr<const ObjectModel> model;
  std::optional<std::int64_t> model_id;
  if (o.db) store = std::make_unique<db::Store>(*o.db);
  if (o.model) {
    model = std::make_shared<ObjectModel>(load_model(*o.model));
    if (store) model_id = store->put_model(model->name, "file:" + *o.model, model_to_json(*model));
  } else if (store) {
    Catalog catalog = Catalog::load(o.data_dir, *store);
    const Scenario* s = catalog.find("two-boxes");
    if (!s) throw std::runtime_error("no two-boxes model in " + o.data_dir + "/models");
    model = s->model;
    model_id = s->model_id;
  } else {
    model = std::make_shared<ObjectModel>(load_model(std::filesystem::path(o.data_dir) / "models" / "two-boxes.json"));
  }
  if (!make_planner(o.planner, *model)) throw std::invalid_argument("unknown planner '" + o.planner + "'");

  const json parameters = {{"planner", o.planner}, {"filter", o.filter},           {"trials", o.trials},
                           {"seed", o.seed},       {"max_actions", o.max_actions}, {"threshold", o.threshold},
                           {"world", "model"}};
  std::optional<std::int64_t> experiment_id;
  if (store) experiment_id = store->begin_experiment("box-recognition", parameters);

  NullSink null_sink;
  std::unique_ptr<db::TrialRecorder> recorder;
  RecognitionSummary running;
  running.confusion.assign(model->num_objects(), std::vector<int>(model->num_objects(), 0));
  const int every = std::max(1, o.trials / 10);

  TrialHooks hooks;
  hooks.begin = [&](int, std::uint64_t seed) -> EventSink& {
    if (!store) return null_sink;
    db::NewTrial t;
    t.experiment_id = experiment_id;
    t.model_id = model_id;
    t.scenario = model->name;
    t.planner = o.planner;
    t.parameters = parameters;
    t.root_seed = seed;
    t.git_version = git_version();
    t.host = host_name();
    recorder = std::make_unique<db::TrialRecorder>(*store, *model, t);
    return *recorder;
  };
  hooks.end = [&](int i, const EpisodeResult& r) {
    if (recorder) recorder->finish(r);
    recorder.reset();
    running.add(r);
    if ((i + 1) % every == 0 || i + 1 == o.trials)
      std::fprintf(stderr, "box-recognition: trial %d/%d  accuracy %.3f  mean actions %.2f\n", i + 1, o.trials,
                   running.accuracy(), running.mean_actions());
  };

  EpisodeConfig config;
  config.max_actions = o.max_actions;
  config.recognition_threshold = o.threshold;
  ModelWorld world(*model);
  RecognitionSummary s =
      run_recognition_experiment(*model, world, o.planner, o.filter, o.trials, o.seed, config, hooks);
  json out = s.to_json(*model);
  out["planner"] = o.planner;
  out["seed"] = o.seed;
  if (experiment_id) {
    out["experiment_id"] = *experiment_id;
    store->finish_experiment(*experiment_id, db::RunStatus::Succeeded, out);
  }

  if (o.json) {
    std::cout << out.dump() << '\n';
  } else {
    std::cout << "box-recognition  planner " << o.planner << "  trials " << s.trials << "  seed " << o.seed << '\n'
              << "accuracy      " << s.accuracy() << '\n'
              << "mean actions  " << s.mean_actions() << '\n'
              << "confusion (rows: truth, columns: recognized)\n";
    std::printf("%-8s", "");
    for (const auto& c : model->objects) std::printf("%8s", c.name.c_str());
    std::printf("\n");
    for (std::size_t t = 0; t < model->num_objects(); ++t) {
      std::printf("%-8s", model->objects[t].name.c_str());
      for (std::size_t r = 0; r < model->num_objects(); ++r) std::printf("%8d", s.confusion[t][r]);
      std::printf("\n");
    }
    std::fflush(stdout);
  }
  return 0;
}

}  // namespace aspectlab::server
