// POST /api/v1/tasks {"kind": "experiment", "name": NAME, ...parameters}: a registered
// experiment (app/experiment_registry.hpp) run by the server's workers. The body is checked
// against the experiment's declaration (unknown fields refused, the field in every error); its
// progress goes out as task progress on /task/status, its findings are the task's result, its
// trials land in the server's store, and the task's cancel stops it.
#pragma once
#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "app/experiment_registry.hpp"
#include "db/store.hpp"
#include "server/task_queue.hpp"

namespace aspectlab::server {

struct ExperimentRequest {
  const app::ExperimentSpec* spec = nullptr;
  nlohmann::json parameters;  // complete: declared defaults filled in
  nlohmann::json to_json() const;
};

ExperimentRequest parse_experiment_request(const nlohmann::json& body);  // throws ApiError
TaskBody make_experiment_task(ExperimentRequest request, db::Store& store, std::filesystem::path data_dir);

}  // namespace aspectlab::server
