// The "recognize" task: one recognition trial (Sec. 4.4.1) of a scenario's model with a
// planner and a filter, recorded in the store step by step and streamed on /belief,
// /plan/trace and /task/status as it runs.
#pragma once
#include <cstdint>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "app/catalog.hpp"
#include "server/channel_hub.hpp"
#include "server/task_queue.hpp"

namespace aspectlab::server {

using app::Catalog;
using app::Scenario;

struct RecognizeRequest {
  std::string scenario;
  std::string planner = "mi";
  std::string filter = "bayes";
  std::string world = "model";
  std::optional<std::string> object;  // drawn from the seed when absent
  std::uint64_t seed = 0;
  int max_actions = 20;
  double threshold = 0.99;
  int step_delay_ms = 0;        // pause after each step so a person can watch it live
  double frame_rate = 10;       // sim world: camera and scene frames per simulated second (0: none)
  double real_time_factor = 1;  // sim world: 1 paces physics to the wall clock, 0 runs flat out
  nlohmann::json to_json() const;
};

// Validates a POST /api/v1/tasks body of kind "recognize"; throws ApiError. A missing seed
// is drawn at random and written into the request, so the trial still replays.
RecognizeRequest parse_recognize_request(const nlohmann::json& body, const Catalog& catalog);

TaskBody make_recognize_task(RecognizeRequest request, const Scenario& scenario, db::Store& store, ChannelHub& hub);

}  // namespace aspectlab::server
