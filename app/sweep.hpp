// Sweeps (docs/architecture.md, "Sweeps"): a grid of sharded batch experiments, each grid point
// and shard one task, run by N local worker processes or submitted to Slurm as one array job
// (one array task per shard), all writing one store. A sweep file:
//   {"name": "planners",
//    "experiments": [{"experiment": "box-recognition", "shards": 4,
//                     "parameters": {"trials": 200, "seed": 1, "world": "model"},
//                     "grid": {"planner": ["mi", "pomdp"]}}],
//    "slurm": {"partition": "debug", "cpus_per_task": 1, "mem_mb": 2048, "time_limit": "01:00:00"}}
// Task k runs `aspectlab experiment NAME ... --experiment-key KEY --shard I/N --db DB`; what a
// task did is read back from the store (its shard's row), so a task run twice adds nothing and
// a failed one can be run again alone.
// Learning is a step of its own, run before the experiments (on Slurm, a first array job the
// experiments' job depends on, afterok):
//   "learn": [{"scene": "two-boxes", "seeds": [1, 2], "episodes": 240}]
// writes one model version per seed into the store, named sweep-ID-SCENE-sSEED; an experiment
// refers to it as "model": "learn:SCENE/SEED" (in its parameters or its grid).
#pragma once
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "app/experiment_registry.hpp"
#include "db/store.hpp"

namespace aspectlab::app {

struct SweepTask {
  int index = 0;  // the array task's number
  bool learns = false;  // a learn step's seed (no shard: `aspectlab learn`), else an experiment's shard
  std::string experiment;
  nlohmann::json parameters;  // the grid point's, as the command line gives them
  std::string point;          // "planner=mi" (the grid's values), for people
  std::string key;            // the experiment the shards join; a learn step's model name
  Shard shard;
  // The command line after the binary.
  std::vector<std::string> arguments(const std::string& db, const std::string& data_dir) const;
};

struct SlurmSettings {
  std::optional<std::string> partition;
  int cpus_per_task = 1;
  int mem_mb = 2048;
  std::string time_limit = "01:00:00";
};

struct SweepSpec {
  std::string name;
  nlohmann::json document;  // as given
  SlurmSettings slurm;
};

// Reads and checks a sweep file's JSON (every experiment registered and shardable, every grid
// point's parameters valid for it); errors name the source and the field (JsonReadError).
SweepSpec read_sweep(const nlohmann::json& document, const std::string& source);
// The tasks of a sweep, numbered from 0: experiments in order, grid points in order (the
// grid's fields by name, values as listed), shards in order.
std::vector<SweepTask> sweep_tasks(const SweepSpec& spec, std::int64_t sweep_id);

struct SweepOptions {
  std::string file;
  std::string engine = "local";  // local | slurm
  std::string db;
  std::string data_dir;
  std::string out = "sweeps";  // Slurm scripts and logs: OUT/sweep-ID/
  int workers = 2;             // local
  bool json = false;
};

// `aspectlab sweep FILE`: stores the sweep, then runs it (local: waits; slurm: submits).
int run_sweep(const SweepOptions& o);
// A sweep as `sweep status --json` and GET /api/v1/sweeps/{id} give it: each task's state (the
// store's shard row and, on Slurm, squeue), the counts, and each experiment with its shards
// merged (app/experiment_shards.hpp).
nlohmann::json sweep_report(db::Store& store, const db::SweepRecord& sweep);
// `aspectlab sweep status ID`: sweep_report, as a table or as its JSON.
int sweep_status(const SweepOptions& o, std::int64_t sweep_id);
// `aspectlab sweep resubmit ID [--task K ...]`: the tasks given, or every task that failed or
// never ran, run again (local) or submitted again (slurm).
int sweep_resubmit(const SweepOptions& o, std::int64_t sweep_id, std::vector<int> tasks);

}  // namespace aspectlab::app
