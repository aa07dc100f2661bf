// Simulation frames as Foxglove messages (JSON encoding): the annotated camera image as
// foxglove.CompressedImage (JPEG, base64 in JSON) and the bodies as foxglove.SceneUpdate cubes
// and cylinders, so the dashboard and Foxglove Studio show the same thing.
#pragma once
#include <cstdint>
#include <string>

#include <nlohmann/json.hpp>

#include "sim/sim_world.hpp"

namespace aspectlab::server {

std::string base64(const unsigned char* data, std::size_t n);
nlohmann::json compressed_image(const sim::SimFrame& f, std::int64_t task_id, std::uint64_t stamp_ns);
nlohmann::json scene_update(const sim::SimFrame& f, std::int64_t task_id, std::uint64_t stamp_ns);
nlohmann::json compressed_image_schema();
nlohmann::json scene_update_schema();

}  // namespace aspectlab::server
