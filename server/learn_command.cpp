#include "server/learn_command.hpp"

#include <cstdio>
#include <fstream>
#include <iostream>

#include <nlohmann/json.hpp>

#include "core/model/aspect_learning.hpp"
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
  Rng rng(derive_seed(o.seed, 41));
  std::vector<InteractionRecord> records;
  const auto record = [&](const Observation& z, std::size_t object, int episode, std::optional<std::size_t> action) {
    InteractionRecord r;
    r.object = object;
    r.episode = episode;
    r.action = action;
    r.gamma.assign(skeleton.programs.size(), -1);
    for (const Reading& reading : z.readings) r.gamma[reading.program] = reading.gamma == Gamma::Plus ? 1 : 0;
    records.push_back(std::move(r));
  };
  for (int e = 0; e < o.episodes; ++e) {
    const std::size_t object = std::size_t(e) % skeleton.objects.size();
    world.reset({object, std::nullopt}, trial_seed(o.seed, std::uint64_t(e)));
    record(world.observe(), object, e, std::nullopt);
    for (int k = 0; k < o.steps; ++k) {
      const std::size_t a = manual[std::uniform_int_distribution<std::size_t>(0, manual.size() - 1)(rng)];
      record(world.execute(a), object, e, a);
    }
    if ((e + 1) % 10 == 0 || e + 1 == o.episodes)
      std::fprintf(stderr, "learn: episode %d/%d, %zu observations\n", e + 1, o.episodes, records.size());
  }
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
