#include "app/worlds.hpp"

#include <algorithm>
#include <map>
#include <mutex>
#include <stdexcept>

#include "core/world/model_world.hpp"

namespace aspectlab::app {

const std::vector<std::string>& world_names() {
  static const std::vector<std::string> names{"model", "sim"};
  return names;
}

bool is_world(const std::string& name) {
  return std::find(world_names().begin(), world_names().end(), name) != world_names().end();
}

std::filesystem::path scene_file(const std::string& data_dir, const std::string& scene) {
  const std::filesystem::path direct(scene);
  if (std::filesystem::exists(direct) && direct.extension() == ".json") return direct;
  return std::filesystem::path(data_dir) / "scenes" / (scene + ".json");
}

std::shared_ptr<const sim::Scene> shared_scene(const std::string& data_dir, const std::string& scene) {
  struct Loaded {
    std::filesystem::file_time_type written;
    std::shared_ptr<const sim::Scene> scene;
  };
  static std::mutex mutex;
  static std::map<std::filesystem::path, Loaded> loaded;
  const std::filesystem::path file = scene_file(data_dir, scene);
  std::error_code ec;
  const auto written = std::filesystem::last_write_time(file, ec);
  const std::lock_guard lock(mutex);
  if (const auto it = loaded.find(file); !ec && it != loaded.end() && it->second.written == written)
    return it->second.scene;
  auto s = std::make_shared<const sim::Scene>(sim::load_scene(file));  // throws naming the file
  if (!ec) loaded[file] = {written, s};
  return s;
}

ObjectModel scene_repertoire(const sim::Scene& scene) {
  ObjectModel m;
  m.name = scene.name;
  if (scene.programs.empty())
    throw std::invalid_argument("scene " + scene.name +
                                " names no programs (its \"programs\" field): the robot's repertoire comes from there");
  m.programs = scene.repertoire();
  for (const auto& obj : scene.objects) m.objects.push_back({obj.name, {}, {}, {}});
  return m;
}

std::unique_ptr<World> make_world(const std::string& name, const ObjectModel& model, const std::string& data_dir,
                                  const std::string& scene, sim::SimOptions options) {
  if (name == "model") return std::make_unique<ModelWorld>(model);
  if (name == "sim") return std::make_unique<sim::SimWorld>(shared_scene(data_dir, scene), model, std::move(options));
  throw std::invalid_argument("no world '" + name + "'; known: model, sim");
}

}  // namespace aspectlab::app
