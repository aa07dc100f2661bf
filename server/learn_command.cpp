#include "server/learn_command.hpp"

#include <cstdio>
#include <fstream>
#include <iostream>

#include <nlohmann/json.hpp>

#include "core/belief/no_belief.hpp"
#include "core/experiment/recognition_experiment.hpp"
#include "core/model/aspect_learning.hpp"
#include "core/plan/random_planner.hpp"
#include "core/model/model_json.hpp"
#include "db/store.hpp"
#include "server/worlds.hpp"
#include "sim/sim_world.hpp"

namespace aspectlab::server {

using nlohmann::json;

int run_learn(const LearnOptions& o) {
  const sim::Scene scene = sim::load_scene(scene_file(o.data_dir, o.scene));
  // The programs the robot has and the objects it is shown: names only, nothing of any model.
  const ObjectModel skeleton = scene_repertoire(scene, o.data_dir);
  sim::SimWorld world(scene, skeleton);
  std::vector<std::size_t> manual;
  for (std::size_t j = 0; j < skeleton.programs.size(); ++j)
    if (skeleton.programs[j].kind == ProgramKind::Manual) manual.push_back(j);
  // Exploration through the one loop: random manual programs, no model to believe anything
  // with, every observation recorded with the object shown (the label) and the action before it.
  RandomPlanner explore = RandomPlanner::exploring(skeleton.num_actions(), manual, o.seed);
  NoBelief no_belief(skeleton.objects.size());
  struct Recorder final : EventSink {
    std::vector<InteractionRecord> records;
    std::size_t programs = 0, object = 0;
    int episode = 0;
    void on_step(const Step& s) override {
      InteractionRecord r;
      r.object = object;
      r.episode = episode;
      r.action = s.action;
      r.gamma.assign(programs, -1);
      for (const Reading& reading : s.observation.readings)
        r.gamma[reading.program] = reading.gamma == Gamma::Plus ? 1 : 0;
      records.push_back(std::move(r));
    }
  } recorder;
  recorder.programs = skeleton.programs.size();
  TrialHooks hooks;
  hooks.present = [&](int e) {
    recorder.episode = e;
    recorder.object = std::size_t(e) % skeleton.objects.size();
    return Presentation{.object = recorder.object};
  };
  hooks.begin = [&](int, std::uint64_t) -> EventSink& { return recorder; };
  hooks.end = [&](int e, const EpisodeResult&) {
    if ((e + 1) % 10 == 0 || e + 1 == o.episodes)
      std::fprintf(stderr, "learn: episode %d/%d, %zu observations\n", e + 1, o.episodes, recorder.records.size());
  };
  EpisodeConfig config;
  config.max_actions = o.steps;
  run_trials(world, explore, no_belief, o.episodes, o.seed, config, hooks);
  const std::vector<InteractionRecord>& records = recorder.records;
  AspectLearningOptions lo;
  lo.seed = o.seed;
  lo.progress = [](const std::string& s) { std::fprintf(stderr, "learn: %s\n", s.c_str()); };
  std::vector<std::string> objects;
  for (const auto& obj : skeleton.objects) objects.push_back(obj.name);
  LearnedModel learned =
      learn_object_model(o.name.value_or(scene.name + "-learned"), skeleton.programs, objects, records, lo);
  const json body = model_to_json(learned.model);
  std::optional<std::int64_t> id;
  if (o.db) {
    db::Store store(*o.db);
    id = store.put_model(
        learned.model.name,
        "learned:" + scene.name + ":seed=" + std::to_string(o.seed) + ":episodes=" + std::to_string(o.episodes), body);
  }
  if (o.out) {
    std::ofstream f(*o.out);
    if (!f) throw std::runtime_error(*o.out + ": cannot write the model");
    f << body.dump(1) << '\n';
  }
  const json summary = {{"model", learned.model.name},
                        {"aspects", learned.aspects},
                        {"observations", records.size()},
                        {"episodes", o.episodes},
                        {"bic", learned.bic},
                        {"model_id", id ? json(*id) : json(nullptr)},
                        {"out", o.out ? json(*o.out) : json(nullptr)}};
  if (o.json)
    std::cout << summary.dump() << '\n';
  else
    std::printf("learned %s: %d aspects from %zu observations%s\n", learned.model.name.c_str(), learned.aspects,
                records.size(), id ? (", stored as model " + std::to_string(*id)).c_str() : "");
  return 0;
}

}  // namespace aspectlab::server
