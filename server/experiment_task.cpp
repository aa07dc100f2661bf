#include "server/experiment_task.hpp"

#include "server/experiments.hpp"
#include "server/json_fields.hpp"

namespace aspectlab::server {

using nlohmann::json;

json ExperimentRequest::to_json() const {
  return {{"kind", "experiment"}, {"name", name}, {"seed", seed}, {"trials", trials}, {"presentations", presentations}};
}

ExperimentRequest parse_experiment_request(const json& body) {
  JsonFields f(body);
  f.required_string("kind");
  ExperimentRequest r;
  r.name = f.required_string("name");
  r.seed = std::uint64_t(f.integer("seed", 0, INT64_MAX).value_or(1));
  r.trials = int(f.integer("trials", 1, 500).value_or(25));
  r.presentations = int(f.integer("presentations", 1, 500).value_or(50));
  f.no_other_fields();
  if (r.name != "mallet-lift" && r.name != "searchtrack")
    throw ApiError(422, "unknown_experiment",
                   "no experiment '" + r.name + "' for the server; known: mallet-lift, searchtrack", "/name");
  return r;
}

TaskBody make_experiment_task(ExperimentRequest req, db::Store& store, std::filesystem::path data_dir) {
  return [req = std::move(req), &store, data_dir = std::move(data_dir)](TaskContext& ctx) {
    json result;
    if (req.name == "mallet-lift") {
      MalletLiftOptions o;
      o.seed = req.seed;
      o.data_dir = data_dir.string();
      int done = 0;
      result = mallet_lift_experiment(o, &store, [&](const json& run) {
        ctx.set_progress({{"phase", "mallet-lift"}, {"runs_done", ++done}, {"runs", 2}, {"last", run["presentation"]}});
      });
    } else {
      SearchTrackOptions_ o;
      o.seed = req.seed;
      o.trials = req.trials;
      o.presentations = req.presentations;
      o.data_dir = data_dir.string();
      result = searchtrack_experiment(o, [&](const json& p) { ctx.set_progress(p); });
    }
    return TaskOutcome{TaskStatus::Succeeded, nullptr, result};
  };
}

}  // namespace aspectlab::server
