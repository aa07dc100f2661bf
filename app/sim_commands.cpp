#include "app/sim_commands.hpp"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <iostream>
#include <numbers>

#include <nlohmann/json.hpp>

#include "app/worlds.hpp"
#include "core/belief/no_belief.hpp"
#include "core/model/model_json.hpp"
#include "core/plan/scripted_planner.hpp"
#include "core/task/episode.hpp"
#include "db/store.hpp"
#include "sim/image_codec.hpp"
#include "sim/sim_world.hpp"

namespace aspectlab::app {

using nlohmann::json;

namespace {

json pose_json(const Eigen::Isometry3d& T) {
  const Eigen::Quaterniond q(T.linear());
  const Eigen::Vector3d rpy = T.linear().eulerAngles(2, 1, 0).reverse() * 180 / std::numbers::pi;
  return {{"position", {T.translation().x(), T.translation().y(), T.translation().z()}},
          {"quaternion", {q.w(), q.x(), q.y(), q.z()}},
          {"rpy_deg", {rpy.x(), rpy.y(), rpy.z()}}};
}

}  // namespace

int run_sim(const SimRunOptions& o) {
  const auto shared = shared_scene(o.data_dir, o.scene);
  const sim::Scene& scene = *shared;
  const ObjectModel model = o.model ? load_model(*o.model) : scene_repertoire(scene);
  std::vector<std::size_t> actions;
  for (const auto& a : o.actions) {
    const auto p = model.find_program(a);
    if (!p) {
      std::string known;
      for (const auto& q : model.programs) known += (known.empty() ? "" : ", ") + q.name;
      throw std::invalid_argument("--actions: no skill '" + a + "'; known: " + known);
    }
    actions.push_back(*p);
  }
  Presentation presentation;
  if (o.object) {
    presentation.object = model.find_object(*o.object);
    if (!presentation.object)
      throw std::invalid_argument("--object: scene " + scene.name + " has no object '" + *o.object + "'");
  }
  int frame_index = 0;
  sim::SimOptions options;
  if (o.out) {
    std::filesystem::create_directories(*o.out);
    options.on_frame = [&](const sim::SimFrame& f) {
      char name[32];
      std::snprintf(name, sizeof name, "frame-%04d.png", frame_index++);
      sim::write_png(std::filesystem::path(*o.out) / name, f.image);
    };
  }
  std::optional<db::Store> store;
  if (o.skills) {
    if (!o.db) throw std::invalid_argument("--skills needs --db: the store that keeps what the skills learned");
    store.emplace(*o.db);
    const auto saved = store->latest_skill_memory(*o.skills);
    options.skills = std::make_shared<sim::SkillMemory>(saved ? sim::SkillMemory::from_json(*saved, scene.camera)
                                                              : sim::SkillMemory(*o.skills));
  }
  sim::SimWorld world(shared, model, options);
  const auto wall = std::chrono::steady_clock::now();

  json steps = json::array();
  // Each step of the one loop, reported with what the world showed.
  struct Report final : EventSink {
    std::function<void(const Observation&, std::optional<std::size_t>)> record;
    void on_step(const Step& s) override { record(s.observation, s.action); }
  } report;
  report.record = [&](const Observation& z, std::optional<std::size_t> action) {
    json tags = json::array();
    for (const auto& t : world.last_percept().tags) tags.push_back(t.detection.id);
    json blobs = json::array();
    for (const auto& b : world.last_percept().blobs)
      blobs.push_back({{"hue", b.hue}, {"area_px", b.area_px}, {"eccentricity", b.eccentricity}});
    json gamma = json::object();
    for (const auto& r : z.readings) gamma[model.programs[r.program].name] = std::string(1, to_char(r.gamma));
    json step = {{"action", action ? json(model.programs[*action].name) : json(nullptr)},
                 {"state", action ? json(std::string(1, control::to_char(world.last_skill().state))) : json(nullptr)},
                 {"tags_detected", tags},
                 {"blobs", blobs},
                 {"gamma", gamma},
                 {"object_pose", pose_json(world.object_pose())},
                 {"region", world.region()},
                 {"aspect", world.true_aspect()},
                 {"sim_time_s", world.time_s()}};
    if (action) {
      step["reason"] = world.last_skill().reason;
      step["skill_duration_s"] = world.last_skill().duration_s;
    }
    if (o.out) step["frame"] = frame_index - 1;
    steps.push_back(step);
    if (!o.json) {
      std::printf("%-9s %-2s tags [", action ? model.programs[*action].name.c_str() : "(start)",
                  action ? std::string(1, control::to_char(world.last_skill().state)).c_str() : "");
      for (std::size_t i = 0; i < tags.size(); ++i) std::printf("%s%d", i ? " " : "", tags[i].get<int>());
      const Eigen::Vector3d p = world.object_pose().translation();
      std::printf("]  %s  box at (%.3f, %.3f, %.3f)  %s\n", world.true_aspect().c_str(), p.x(), p.y(), p.z(),
                  action ? world.last_skill().reason.c_str() : "");
    }
    std::fprintf(stderr, "sim run: step %zu/%zu\n", steps.size() - 1, actions.size());
  };
  ScriptedPlanner script(model.num_actions(), actions);
  NoBelief no_belief(model.objects.size());
  EpisodeConfig config;
  config.max_actions = int(actions.size());
  run_episode(world, no_belief, script, report, presentation, o.seed, config);
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall).count();
  if (store) store->put_skill_memory(*o.skills, options.skills->to_json());
  if (o.json)
    std::cout << json{{"scene", scene.name},
                      {"object", model.objects[world.true_object()].name},
                      {"seed", o.seed},
                      {"steps", steps},
                      {"sim_time_s", world.time_s()},
                      {"wall_time_s", wall_s}}
                     .dump()
              << '\n';
  else
    std::printf("%s, %s, seed %llu: %.2f s simulated in %.3f s\n", scene.name.c_str(),
                model.objects[world.true_object()].name.c_str(), static_cast<unsigned long long>(o.seed),
                world.time_s(), wall_s);
  return 0;
}

}  // namespace aspectlab::app
