// The store: immutable model versions, experiments (whole or in shards), trials and their steps,
// in an SQLite file (WAL journal, foreign keys on) or a PostgreSQL database shared by many
// processes and hosts (db/sql.hpp); the schema migrated at open (db/migrations.hpp). Steps are
// committed as they happen, so a killed process loses at most the step in flight; trials left
// RUNNING by a process of this host that no longer exists are marked FAILED ("interrupted").
// Thread-safe: writes go through one connection under one mutex; reads (what REST serves) each
// take a read-only connection from a pool, so they run beside one another and beside writes.
#pragma once
#include <cstdint>
#include <filesystem>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "db/sql.hpp"

namespace aspectlab::db {

enum class RunStatus { Running, Succeeded, Failed, Cancelled };
std::string_view to_string(RunStatus s);
std::optional<RunStatus> parse_run_status(std::string_view s);

struct ModelRecord {
  std::int64_t id = 0;
  std::string name;
  int version = 0;
  std::string source;  // where it came from: "file:<path>" or "learned:<experiment>"
  std::string created_at;
  nlohmann::json body;
};

struct NewTrial {
  std::optional<std::int64_t> experiment_id;
  std::optional<std::int64_t> model_id;
  std::string scenario;
  std::string planner;
  nlohmann::json parameters = nlohmann::json::object();
  std::uint64_t root_seed = 0;  // must be < 2^63
  std::string git_version;
  std::string host;
  std::optional<int> trial_index;  // its place in a batch experiment (what a shard runs by)
};

struct TrialRecord {
  std::int64_t id = 0;
  std::optional<std::int64_t> experiment_id;
  std::optional<std::int64_t> model_id;
  std::string scenario, planner;
  nlohmann::json parameters;
  std::uint64_t root_seed = 0;
  std::string git_version, host;
  std::optional<int> trial_index;
  RunStatus status = RunStatus::Running;
  std::optional<std::string> status_detail;
  std::string started_at;
  std::optional<std::string> ended_at;
  nlohmann::json result;  // null until the trial ends
  std::int64_t step_count = 0;
};

struct TrialFilter {
  std::optional<std::string> scenario, planner;
  std::optional<RunStatus> status;
  std::optional<std::int64_t> experiment_id;
};

struct TrialPage {
  std::vector<TrialRecord> trials;
  std::optional<std::string> next_page_token;
};

struct ExperimentRecord {
  std::int64_t id = 0;
  std::string name;
  nlohmann::json parameters;
  RunStatus status = RunStatus::Running;
  nlohmann::json summary;  // the findings; null until it ends
  std::string created_at;
  std::optional<std::string> ended_at;
  std::int64_t trial_count = 0;    // trials stored under it
  std::optional<std::string> key;  // a sharded experiment's: what its shards join it by
};

// One shard of a sharded experiment: shard i of n runs the trials k with k mod n = i.
struct ShardRecord {
  int index = 0, count = 0;
  RunStatus status = RunStatus::Running;
  std::optional<std::string> detail;
  std::string host;
  std::string started_at;
  std::optional<std::string> ended_at;
  nlohmann::json summary;  // the shard's own findings; null until it ends
  std::int64_t trial_count = 0;
};

struct ExperimentPage {
  std::vector<ExperimentRecord> experiments;
  std::optional<std::string> next_page_token;
};

struct StepRecord {
  int index = 0;
  std::optional<std::string> action;
  nlohmann::json data;
  std::string created_at;
};

// A sweep (app/sweep.hpp) as stored: what it was given, how it runs, the scheduler's job ids.
struct SweepRecord {
  std::int64_t id = 0;
  std::string name;
  nlohmann::json spec;
  std::string engine;                             // local | slurm
  nlohmann::json jobs = nlohmann::json::array();  // Slurm job ids, the first submission's first
  std::string created_at;
};

// A server task as the store keeps it (the server's TaskInfo, without the server's types).
// One camera frame of a sim trial as it was streamed: step_index is the step the frame leads to
// (frames while an action runs belong to the step that action reaches).
struct FrameRecord {
  int frame_index = 0;
  int step_index = 0;
  double sim_time_s = 0;
  std::string jpeg;
  nlohmann::json tags;   // ids of the tags detected in it
  nlohmann::json scene;  // foxglove.SceneUpdate entities, without their timestamps
};

struct TaskRow {
  std::int64_t id = 0;
  std::string kind;
  nlohmann::json request;
  std::string status;  // QUEUED, RUNNING, SUCCEEDED, FAILED, CANCELLED
  std::optional<std::int64_t> trial_id;
  nlohmann::json progress = nlohmann::json::object(), error, result;
  std::string created_at;
  std::optional<std::string> started_at, ended_at;
};

class InvalidPageToken : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

class Store {
 public:
  // A file path (SQLite) or a postgresql:// URL.
  explicit Store(const std::string& location);
  const std::string& location() const { return location_; }
  Dialect dialect() const { return c_.dialect(); }

  int schema_version();
  int interrupted_at_open() const { return interrupted_at_open_; }
  // Trials of this host whose runner is gone (a CLI experiment killed while the server runs)
  // marked FAILED (interrupted); the count. The server calls it every few seconds.
  int mark_dead_runners();

  // Models: a body equal to the latest version of that name is not stored again.
  std::int64_t put_model(const std::string& name, const std::string& source, const nlohmann::json& body);
  std::vector<ModelRecord> models();  // without bodies
  std::optional<ModelRecord> model(std::int64_t id);
  std::optional<ModelRecord> latest_model(const std::string& name);  // its newest version, with its body

  // Policies: one per (model version, task, solver settings); a second put of the same key is ignored.
  struct PolicyRecord {
    std::int64_t id = 0;
    double lower = 0, upper = 0;
    nlohmann::json body;
  };
  std::optional<PolicyRecord> policy(std::int64_t model_id, const std::string& task, const std::string& solver);
  void put_policy(std::int64_t model_id, const std::string& task, const std::string& solver, double lower, double upper,
                  const nlohmann::json& body);

  // What skills learned (a SkillMemory's JSON): every save is a new version; the latest is read.
  std::int64_t put_skill_memory(const std::string& name, const nlohmann::json& body);
  std::optional<nlohmann::json> latest_skill_memory(const std::string& name);
  int skill_memory_versions(const std::string& name);

  std::int64_t begin_experiment(const std::string& name, const nlohmann::json& parameters);
  void finish_experiment(std::int64_t id, RunStatus status, const nlohmann::json& summary);
  std::optional<ExperimentRecord> experiment(std::int64_t id);
  // Newest first, optionally of one name; page_token as for trials.
  ExperimentPage experiments(const std::optional<std::string>& name, int page_size,
                             const std::optional<std::string>& page_token);

  // Sharded experiments. join_experiment gives the experiment of that key, made with these
  // parameters if it is new; a key already used with other parameters or another name throws.
  std::int64_t join_experiment(const std::string& key, const std::string& name, const nlohmann::json& parameters);
  enum class ShardClaim { Claimed, AlreadyDone };
  // Claims shard `index` of `count` for this process. A shard that SUCCEEDED is left as it is
  // (AlreadyDone: running it again adds nothing); a failed, cancelled or interrupted one loses
  // its trials and is claimed afresh; one whose runner still lives, or another shard count than
  // the experiment's, throws DbError.
  ShardClaim claim_shard(std::int64_t experiment_id, int index, int count);
  // Records the shard's end. When every shard of the experiment has SUCCEEDED, gives their
  // summaries in shard order (for the caller to merge and finish the experiment with).
  std::optional<std::vector<nlohmann::json>> finish_shard(std::int64_t experiment_id, int index, RunStatus status,
                                                          const std::optional<std::string>& detail,
                                                          const nlohmann::json& summary);
  std::vector<ShardRecord> shards(std::int64_t experiment_id);  // in shard order
  std::optional<ExperimentRecord> experiment_by_key(const std::string& key);

  std::int64_t add_sweep(const std::string& name, const nlohmann::json& spec, const std::string& engine);
  void add_sweep_job(std::int64_t sweep_id, const std::string& job);
  std::optional<SweepRecord> sweep(std::int64_t id);
  std::vector<SweepRecord> sweeps(int limit);  // newest first
  // Every shard's summary, in shard order, once all have SUCCEEDED.
  std::optional<std::vector<nlohmann::json>> completed_shards(std::int64_t experiment_id);
  // Trials of a batch experiment in trial order (trial_index; those without one last, by id).
  std::vector<TrialRecord> experiment_trials(std::int64_t experiment_id);

  std::int64_t begin_trial(const NewTrial& t);
  void append_step(std::int64_t trial_id, int index, const std::optional<std::string>& action,
                   const nlohmann::json& data);
  void finish_trial(std::int64_t trial_id, RunStatus status, const std::optional<std::string>& detail,
                    const nlohmann::json& result);
  std::optional<TrialRecord> trial(std::int64_t id);
  // Newest first; page_token is the opaque next_page_token of the page before.
  TrialPage trials(const TrialFilter& filter, int page_size, const std::optional<std::string>& page_token);
  std::vector<StepRecord> steps(std::int64_t trial_id);
  void append_frames(std::int64_t trial_id, const std::vector<FrameRecord>& frames);  // one transaction
  std::vector<FrameRecord> frames(std::int64_t trial_id);
  std::int64_t frame_count(std::int64_t trial_id);

  // Tasks: stored when accepted (the store numbers them), rewritten on every change.
  std::int64_t add_task(const TaskRow& t);
  void update_task(const TaskRow& t);
  std::optional<TaskRow> task(std::int64_t id);
  std::vector<TaskRow> tasks(int limit);  // newest first
  // After a restart: tasks left RUNNING are marked FAILED (interrupted, with `error`); those
  // still QUEUED are returned, oldest first, for the server to run.
  std::vector<TaskRow> recover_tasks(const nlohmann::json& error);

 private:
  void migrate();
  static std::optional<std::vector<nlohmann::json>> completed_shards(Connection& c, std::int64_t experiment_id);
  int mark_interrupted(bool other_hosts);

  class Reader;
  std::string location_;
  std::mutex mutex_;
  Connection c_;
  std::mutex readers_mutex_;
  std::vector<std::unique_ptr<Connection>> readers_;  // idle read connections
  int interrupted_at_open_ = 0;
};

std::string utc_now_iso8601();

}  // namespace aspectlab::db
