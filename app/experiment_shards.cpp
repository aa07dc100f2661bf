#include "app/experiment_shards.hpp"

#include "app/experiment_registry.hpp"
#include "core/util/fnv.hpp"

namespace aspectlab::app {

using nlohmann::json;

std::string default_experiment_key(const std::string& name, const json& parameters) {
  return name + ":" + fnv1a_hex(parameters.dump());  // of the parameters as stored
}

json shard_report(db::Store& store, const db::ExperimentRecord& experiment) {
  const std::vector<db::ShardRecord> shards = store.shards(experiment.id);
  if (shards.empty()) return nullptr;
  const int count = shards.front().count;
  json succeeded = json::array(), running = json::array(), failed = json::array(), missing = json::array();
  std::vector<json> done;
  std::vector<bool> seen(std::size_t(count), false);
  for (const db::ShardRecord& s : shards) {
    seen[std::size_t(s.index)] = true;
    switch (s.status) {
      case db::RunStatus::Succeeded:
        succeeded.push_back(s.index);
        if (!s.summary.is_null()) done.push_back(s.summary);
        break;
      case db::RunStatus::Running:
        running.push_back(s.index);
        break;
      case db::RunStatus::Failed:
      case db::RunStatus::Cancelled:
        failed.push_back({{"index", s.index}, {"detail", s.detail ? json(*s.detail) : json(nullptr)}});
        break;
    }
  }
  for (int i = 0; i < count; ++i)
    if (!seen[std::size_t(i)]) missing.push_back(i);
  json findings = nullptr;
  const ExperimentSpec* spec = ExperimentRegistry::instance().find(experiment.name);
  if (!done.empty() && spec && spec->merge) {
    findings = spec->merge(done);
    findings.erase("shard");
    findings["experiment_id"] = experiment.id;
  }
  return {{"count", count},      {"succeeded", succeeded}, {"running", running},
          {"failed", failed},    {"missing", missing},     {"complete", int(succeeded.size()) == count},
          {"findings", findings}};
}

}  // namespace aspectlab::app
