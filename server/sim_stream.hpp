// Simulation frames as Foxglove messages (JSON encoding): the annotated camera image as
// foxglove.CompressedImage (JPEG, base64 in JSON) and the bodies as foxglove.SceneUpdate cubes
// and cylinders, so the dashboard and Foxglove Studio show the same thing, live and replayed.
#pragma once
#include <cstdint>
#include <string>

#include <nlohmann/json.hpp>

#include "db/store.hpp"
#include "sim/sim_world.hpp"

namespace aspectlab::server {

std::string base64(const unsigned char* data, std::size_t n);
// A frame encoded once (JPEG, tag ids, the bodies as SceneUpdate entities): streamed live, and
// stored with its trial for replay. The caller numbers it (frame_index, step_index).
db::FrameRecord encode_frame(const sim::SimFrame& f);
// task_id 0: a trial that ran as no task (a CLI experiment); the field is left out.
nlohmann::json compressed_image(const db::FrameRecord& f, std::int64_t task_id, std::uint64_t stamp_ns);
nlohmann::json scene_update(const db::FrameRecord& f, std::int64_t task_id, std::uint64_t stamp_ns);
nlohmann::json compressed_image_schema();
nlohmann::json scene_update_schema();

}  // namespace aspectlab::server
