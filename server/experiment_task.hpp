// POST /api/v1/tasks {"kind": "experiment", "name": "mallet-lift" | "searchtrack", ...}: the
// CLI's experiments run by the server's workers, their progress on /task/status and their
// findings as the task's result; mallet-lift stores its trials in the server's store.
#pragma once
#include <filesystem>

#include <nlohmann/json.hpp>

#include "db/store.hpp"
#include "server/task_queue.hpp"

namespace aspectlab::server {

struct ExperimentRequest {
  std::string name;
  std::uint64_t seed = 1;
  int trials = 25, presentations = 50;  // searchtrack
  nlohmann::json to_json() const;
};

ExperimentRequest parse_experiment_request(const nlohmann::json& body);  // throws ApiError
TaskBody make_experiment_task(ExperimentRequest request, db::Store& store, std::filesystem::path data_dir);

}  // namespace aspectlab::server
