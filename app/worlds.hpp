// The worlds a trial can run in, by name: "model" samples the object model (ModelWorld),
// "sim" runs physics, the robot and the camera (sim::SimWorld) in the scene named like the
// model's scenario (data/scenes/<name>.json).
#pragma once
#include <memory>
#include <string>
#include <vector>

#include "core/model/object_model.hpp"
#include "core/world/world.hpp"
#include "sim/sim_world.hpp"

namespace aspectlab::app {

const std::vector<std::string>& world_names();
bool is_world(const std::string& name);
std::filesystem::path scene_file(const std::string& data_dir, const std::string& scene);
// The scene, read once and shared read-only by every world made from it in this process (read
// again only when the file changed); a scene name or a path to a .json file.
std::shared_ptr<const sim::Scene> shared_scene(const std::string& data_dir, const std::string& scene);

// What a robot in a scene can do and be shown, names only (no aspects): the scene's "programs"
// (throws if it lists none); the scene's objects.
ObjectModel scene_repertoire(const sim::Scene& scene);

std::unique_ptr<World> make_world(const std::string& name, const ObjectModel& model, const std::string& data_dir,
                                  const std::string& scene, sim::SimOptions options = {});

}  // namespace aspectlab::app
