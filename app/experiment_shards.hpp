// A sharded experiment as a whole (docs/architecture.md, "Sweeps"): shard I of N runs trials
// k ≡ I (mod N) of one batch and stores them under one experiment record, found by its key.
// What the shards are (done, running, failed, missing) and the findings of those done, merged
// by the experiment's own merge (app/experiment_registry.hpp); the CLI's `experiment results`
// and the REST experiment view show the same.
#pragma once
#include <cstdint>
#include <string>

#include <nlohmann/json.hpp>

#include "db/store.hpp"

namespace aspectlab::app {

// The key shards of one experiment meet by when none is given: the name and a fingerprint of
// the parameters (the same parameters, the same experiment).
std::string default_experiment_key(const std::string& name, const nlohmann::json& parameters);

// {"count": N, "succeeded": [...], "running": [...], "failed": [{"index", "detail"}],
//  "missing": [...], "complete": bool, "findings": the succeeded shards' merged (null if none)}
// for a sharded experiment; null for one that ran whole.
nlohmann::json shard_report(db::Store& store, const db::ExperimentRecord& experiment);

}  // namespace aspectlab::app
