#include "server/experiment_task.hpp"

#include "server/experiments.hpp"
#include "server/json_fields.hpp"
#include "server/visual_recognition.hpp"

namespace aspectlab::server {

using nlohmann::json;

json ExperimentRequest::to_json() const {
  json j = {{"kind", "experiment"}, {"name", name}, {"seed", seed}, {"presentations", presentations}};
  if (trials) j["trials"] = *trials;
  if (model) j["model"] = *model;
  return j;
}

ExperimentRequest parse_experiment_request(const json& body) {
  JsonFields f(body);
  f.required_string("kind");
  ExperimentRequest r;
  r.name = f.required_string("name");
  r.seed = std::uint64_t(f.integer("seed", 0, INT64_MAX).value_or(1));
  if (const auto t = f.integer("trials", 1, 1000)) r.trials = int(*t);
  r.presentations = int(f.integer("presentations", 1, 500).value_or(50));
  r.model = f.string("model");
  f.no_other_fields();
  if (r.name != "mallet-lift" && r.name != "searchtrack" && r.name != "visual-recognition")
    throw ApiError(422, "unknown_experiment",
                   "no experiment '" + r.name + "' for the server; known: mallet-lift, searchtrack, visual-recognition",
                   "/name");
  // Over HTTP a model is a name under data/models or a stored id, never a path on the server.
  if (r.model &&
      (r.model->empty() || r.model->find_first_not_of("abcdefghijklmnopqrstuvwxyz0123456789-_") != std::string::npos))
    throw ApiError(422, "invalid_field", "model: a model name (a-z, 0-9, - and _) or a stored model id", "/model");
  if (r.model && r.name == "searchtrack")
    throw ApiError(422, "invalid_field", "model: searchtrack learns a skill and takes no object model", "/model");
  return r;
}

TaskBody make_experiment_task(ExperimentRequest req, db::Store& store, std::filesystem::path data_dir) {
  return [req = std::move(req), &store, data_dir = std::move(data_dir)](TaskContext& ctx) {
    json result;
    const Termination stop = Termination().with_cancel(ctx.cancel_token());
    if (req.name == "mallet-lift") {
      MalletLiftOptions o;
      o.seed = req.seed;
      if (req.model) o.model = *req.model;
      o.data_dir = data_dir.string();
      o.stop = stop;
      int done = 0;
      result = mallet_lift_experiment(o, &store, [&](const json& run) {
        ctx.set_progress({{"phase", "mallet-lift"}, {"runs_done", ++done}, {"runs", 2}, {"last", run["presentation"]}});
      });
    } else if (req.name == "visual-recognition") {
      VisualRecognitionOptions o;
      o.seed = req.seed;
      o.trials = req.trials.value_or(o.trials);
      if (req.model) o.model = *req.model;
      o.data_dir = data_dir.string();
      o.stop = stop;
      result = visual_recognition_experiment(o, &store, [&](const json& p) { ctx.set_progress(p); });
    } else {
      SearchTrackOptions_ o;
      o.seed = req.seed;
      o.trials = req.trials.value_or(o.trials);
      o.presentations = req.presentations;
      o.data_dir = data_dir.string();
      o.stop = stop;
      result = searchtrack_experiment(o, &store, [&](const json& p) { ctx.set_progress(p); });
    }
    return TaskOutcome{ctx.cancelled() ? TaskStatus::Cancelled : TaskStatus::Succeeded, nullptr, result};
  };
}

}  // namespace aspectlab::server
