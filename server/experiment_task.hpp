// POST /api/v1/tasks {"kind": "experiment", "name": "mallet-lift" | "searchtrack" |
// "visual-recognition", ...}: the CLI's experiments run by the server's workers, their progress
// on /task/status, their findings as the task's result and their trials in the server's store.
#pragma once
#include <filesystem>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "db/store.hpp"
#include "server/task_queue.hpp"

namespace aspectlab::server {

struct ExperimentRequest {
  std::string name;
  std::uint64_t seed = 1;
  std::optional<int> trials;         // searchtrack: 25; visual-recognition: 140
  int presentations = 50;            // searchtrack
  std::optional<std::string> model;  // a model name under data/models or a stored model id
  nlohmann::json to_json() const;
};

ExperimentRequest parse_experiment_request(const nlohmann::json& body);  // throws ApiError
TaskBody make_experiment_task(ExperimentRequest request, db::Store& store, std::filesystem::path data_dir);

}  // namespace aspectlab::server
