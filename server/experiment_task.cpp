#include "server/experiment_task.hpp"

#include "server/problem.hpp"

namespace aspectlab::server {

using nlohmann::json;

json ExperimentRequest::to_json() const {
  json j = parameters;
  j["kind"] = "experiment";
  j["name"] = spec->name;
  return j;
}

ExperimentRequest parse_experiment_request(const json& body) {
  if (!body.is_object()) throw ApiError(422, "wrong_type", "the body must be a JSON object", "");
  const auto name = body.find("name");
  if (name == body.end() || name->is_null()) throw ApiError(422, "missing_field", "field 'name' is required", "/name");
  if (!name->is_string()) throw ApiError(422, "wrong_type", "field 'name' must be a string", "/name");
  const app::ExperimentRegistry& registry = app::ExperimentRegistry::instance();
  const app::ExperimentSpec* spec = registry.find(*name);
  if (!spec || !spec->over_rest) {
    std::string known;
    for (const auto& s : registry.all())
      if (s.over_rest) known += (known.empty() ? "" : ", ") + s.name;
    throw ApiError(422, "unknown_experiment", "no experiment " + name->dump() + "; known: " + known, "/name");
  }
  json parameters = body;
  parameters.erase("kind");
  parameters.erase("name");
  try {
    return {spec, app::ExperimentRegistry::read_parameters(*spec, parameters, true)};
  } catch (const app::ParameterError& e) {
    throw ApiError(422, e.code, e.what(), e.field.empty() ? "" : "/" + e.field);
  }
}

TaskBody make_experiment_task(ExperimentRequest req, db::Store& store, std::filesystem::path data_dir) {
  return [req = std::move(req), &store, data_dir = std::move(data_dir)](TaskContext& ctx) {
    app::ExperimentContext run;
    run.store = &store;
    run.data_dir = data_dir.string();
    run.stop = Termination().with_cancel(ctx.cancel_token());
    run.progress = [&ctx, name = req.spec->name](const json& p) {
      json progress = p;
      progress["phase"] = name;
      ctx.set_progress(std::move(progress));
    };
    json result = req.spec->run(req.parameters, run);
    return TaskOutcome{ctx.cancelled() ? TaskStatus::Cancelled : TaskStatus::Succeeded, nullptr, std::move(result)};
  };
}

}  // namespace aspectlab::server
