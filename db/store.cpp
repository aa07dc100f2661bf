#include "db/store.hpp"

#include <cstdio>

#include <unistd.h>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <ctime>
#include <fstream>
#include <sstream>

#include "core/util/fnv.hpp"
#include "db/migrations.hpp"

namespace aspectlab::db {

using nlohmann::json;

std::string_view to_string(RunStatus s) {
  switch (s) {
    case RunStatus::Running:
      return "RUNNING";
    case RunStatus::Succeeded:
      return "SUCCEEDED";
    case RunStatus::Failed:
      return "FAILED";
    case RunStatus::Cancelled:
      return "CANCELLED";
  }
  return "?";
}

std::optional<RunStatus> parse_run_status(std::string_view s) {
  for (RunStatus r : {RunStatus::Running, RunStatus::Succeeded, RunStatus::Failed, RunStatus::Cancelled})
    if (to_string(r) == s) return r;
  return std::nullopt;
}

std::string utc_now_iso8601() {
  using namespace std::chrono;
  const auto now = system_clock::now();
  const std::time_t t = system_clock::to_time_t(now);
  const long ms = long(duration_cast<milliseconds>(now.time_since_epoch()).count() % 1000);
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[40];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%S", &tm);
  char out[48];
  std::snprintf(out, sizeof out, "%s.%03ldZ", buf, ms);
  return out;
}

namespace {

std::string this_host() {
  char h[256] = {};
  gethostname(h, sizeof h - 1);
  return h;
}

bool process_alive(std::int64_t pid) {
  if (pid <= 0) return false;
  return ::kill(pid_t(pid), 0) == 0 || errno == EPERM;
}

// A process as no other can be: this boot, its pid and when it started (/proc/PID/stat's 22nd
// field, clock ticks since boot). A pid given again (PID 1 of a restarted container, a reused
// number) names another process; empty when the process is gone or /proc is not there.
std::string process_identity(std::int64_t pid) {
  std::ifstream boot("/proc/sys/kernel/random/boot_id"), stat("/proc/" + std::to_string(pid) + "/stat");
  std::string boot_id, line;
  if (!std::getline(boot, boot_id) || !std::getline(stat, line)) return {};
  const auto close = line.rfind(')');  // the command name may hold spaces and parentheses
  if (close == std::string::npos) return {};
  std::istringstream fields(line.substr(close + 2));
  std::string field;
  for (int k = 3; k <= 22 && fields >> field; ++k)  // fields 3.. follow the name
    if (k == 22) return boot_id + ":" + std::to_string(pid) + ":" + field;
  return {};
}

// Whether the runner a trial names is still running: by identity where it was recorded, by pid
// for trials from before it was.
bool runner_alive(std::int64_t pid, const std::optional<std::string>& runner) {
  if (!runner) return process_alive(pid);
  return !runner->empty() && process_identity(pid) == *runner;
}

std::optional<std::int64_t> opt_int(const Statement& s, int col) {
  if (s.is_null(col)) return std::nullopt;
  return s.int64(col);
}
std::optional<std::string> opt_text(const Statement& s, int col) {
  if (s.is_null(col)) return std::nullopt;
  return s.text(col);
}

constexpr const char* kTrialColumns =
    "t.id, t.experiment_id, t.model_id, t.scenario, t.planner, t.parameters, t.root_seed, t.git_version, t.host, "
    "t.status, t.status_detail, t.started_at, t.ended_at, t.result, "
    "(SELECT count(*) FROM trial_steps s WHERE s.trial_id = t.id), t.trial_index";

TrialRecord read_trial(const Statement& s) {
  TrialRecord t;
  t.id = s.int64(0);
  t.experiment_id = opt_int(s, 1);
  t.model_id = opt_int(s, 2);
  t.scenario = s.text(3);
  t.planner = s.text(4);
  t.parameters = json::parse(s.text(5));
  t.root_seed = std::uint64_t(s.int64(6));
  t.git_version = s.text(7);
  t.host = s.text(8);
  t.status = parse_run_status(s.text(9)).value_or(RunStatus::Failed);
  t.status_detail = opt_text(s, 10);
  t.started_at = s.text(11);
  t.ended_at = opt_text(s, 12);
  t.result = s.is_null(13) ? json(nullptr) : json::parse(s.text(13));
  t.step_count = s.int64(14);
  if (!s.is_null(15)) t.trial_index = int(s.int64(15));
  return t;
}

// Page tokens are opaque to clients; inside they carry the listing's letter (t: trials,
// e: experiments), the last id of the page before and, when the listing is filtered, a
// fingerprint of the filters: a token is good only for the listing that gave it (AIP-158).
std::string fingerprint(const std::vector<std::optional<std::string>>& filters) {
  if (std::none_of(filters.begin(), filters.end(), [](const auto& v) { return v.has_value(); })) return {};
  std::string key;
  for (const std::optional<std::string>& v : filters) key += v ? "=" + *v + "\x1f" : "-\x1f";
  return fnv1a_hex(key);
}

std::string filter_fingerprint(const TrialFilter& f) {
  return fingerprint({f.scenario, f.planner,
                      f.status ? std::optional<std::string>(std::string(to_string(*f.status))) : std::nullopt,
                      f.experiment_id ? std::optional<std::string>(std::to_string(*f.experiment_id)) : std::nullopt});
}

std::string encode_token(char listing, std::int64_t last_id, const std::string& print) {
  return listing + std::to_string(last_id) + (print.empty() ? "" : "." + print);
}

std::int64_t decode_token(char listing, const std::string& tok, const std::string& expected_print) {
  const auto dot = tok.find('.');
  const std::string id = tok.substr(0, dot), print = dot == std::string::npos ? "" : tok.substr(dot + 1);
  if (id.size() < 2 || id.size() > 20 || id[0] != listing)
    throw InvalidPageToken("page_token is not one this server issued");
  std::int64_t v = 0;
  for (std::size_t i = 1; i < id.size(); ++i) {
    if (id[i] < '0' || id[i] > '9') throw InvalidPageToken("page_token is not one this server issued");
    if (v > (INT64_MAX - (id[i] - '0')) / 10) throw InvalidPageToken("page_token is not one this server issued");
    v = v * 10 + (id[i] - '0');
  }
  if (print != expected_print)
    throw InvalidPageToken("page_token belongs to a listing with other filters; start again without it");
  return v;
}

constexpr const char* kExperimentColumns =
    "e.id, e.name, e.parameters, e.status, e.summary, e.created_at, e.ended_at, "
    "(SELECT COUNT(*) FROM trials t WHERE t.experiment_id = e.id), e.key";

ExperimentRecord read_experiment(const Statement& s) {
  ExperimentRecord e;
  e.id = s.int64(0);
  e.name = s.text(1);
  e.parameters = json::parse(s.text(2));
  e.status = *parse_run_status(s.text(3));
  e.summary = s.is_null(4) ? json(nullptr) : json::parse(s.text(4));
  e.created_at = s.text(5);
  e.ended_at = opt_text(s, 6);
  e.trial_count = s.int64(7);
  e.key = opt_text(s, 8);
  return e;
}

}  // namespace

// A read-only connection taken from the pool for one query and given back after.
class Store::Reader {
 public:
  explicit Reader(Store& s) : s_(s) {
    {
      std::lock_guard lock(s_.readers_mutex_);
      if (!s_.readers_.empty()) {
        c_ = std::move(s_.readers_.back());
        s_.readers_.pop_back();
      }
    }
    if (!c_) c_ = std::make_unique<Connection>(s_.location_, Connection::Mode::ReadOnly);
  }
  ~Reader() {
    std::lock_guard lock(s_.readers_mutex_);
    s_.readers_.push_back(std::move(c_));
  }
  Reader(const Reader&) = delete;
  Reader& operator=(const Reader&) = delete;
  Connection& operator*() { return *c_; }

 private:
  Store& s_;
  std::unique_ptr<Connection> c_;
};

Store::Store(const std::string& location) : location_(location), c_(location) {
  std::lock_guard lock(mutex_);
  if (c_.dialect() == Dialect::Sqlite) {
    Statement(c_, "PRAGMA journal_mode = WAL").run();
    Statement(c_, "PRAGMA synchronous = NORMAL").run();  // WAL + NORMAL: a killed process loses no commit
    Statement(c_, "PRAGMA foreign_keys = ON").run();
  }
  migrate();
  // A file is this host's alone, so at open its RUNNING trials of other hosts are stale too; a
  // shared database's trials of other hosts may be running there now.
  interrupted_at_open_ = mark_interrupted(c_.dialect() == Dialect::Sqlite);
}

int Store::mark_dead_runners() {
  std::lock_guard lock(mutex_);
  return mark_interrupted(false);
}

void Store::migrate() {
  Transaction tx(c_);  // the write lock first: processes that open one new database at once take turns
  Statement(c_, "CREATE TABLE IF NOT EXISTS schema_version (version INTEGER NOT NULL)").run();
  int version = 0;
  {
    Statement q(c_, "SELECT max(version) FROM schema_version");
    if (q.step() && !q.is_null(0)) version = int(q.int64(0));
  }
  const auto& m = migrations(c_.dialect());
  if (version > int(m.size()))
    throw DbError("database schema version " + std::to_string(version) + " is newer than this build knows (" +
                  std::to_string(m.size()) + ")");
  for (int v = version; v < int(m.size()); ++v) {
    c_.execute_script(m[std::size_t(v)]);
    Statement(c_, "INSERT INTO schema_version (version) VALUES (?)").bind(1, v + 1).run();
  }
  tx.commit();
}

int Store::mark_interrupted(bool other_hosts) {
  const std::string host = this_host();
  std::vector<std::int64_t> dead;
  {
    Statement q(c_, "SELECT id, host, runner_pid, runner FROM trials WHERE status = 'RUNNING'");
    while (q.step())
      if (q.text(1) != host ? other_hosts : !runner_alive(q.int64(2), opt_text(q, 3))) dead.push_back(q.int64(0));
  }
  // A trial from another host cannot be checked; at open it is marked too, since this file is local.
  // (A dead runner's pid reused by a live process leaves its trial RUNNING until that one ends.)
  for (std::int64_t id : dead)
    Statement(c_,
              "UPDATE trials SET status = 'FAILED', status_detail = 'interrupted', ended_at = ? "
              "WHERE id = ? AND status = 'RUNNING'")
        .bind(1, utc_now_iso8601())
        .bind(2, id)
        .run();
  // A sharded experiment stays RUNNING between its shards; its shards are marked instead.
  Statement(c_,
            "UPDATE experiments SET status = 'FAILED', ended_at = ? WHERE status = 'RUNNING' AND NOT EXISTS "
            "(SELECT 1 FROM trials t WHERE t.experiment_id = experiments.id AND t.status = 'RUNNING') AND NOT EXISTS "
            "(SELECT 1 FROM experiment_shards h WHERE h.experiment_id = experiments.id)")
      .bind(1, utc_now_iso8601())
      .run();
  std::vector<std::pair<std::int64_t, std::int64_t>> dead_shards;
  {
    Statement q(c_,
                "SELECT experiment_id, shard_index, host, runner_pid, runner FROM experiment_shards "
                "WHERE status = 'RUNNING'");
    while (q.step())
      if (q.text(2) != host ? other_hosts : !runner_alive(q.int64(3), opt_text(q, 4)))
        dead_shards.emplace_back(q.int64(0), q.int64(1));
  }
  for (const auto& [experiment, index] : dead_shards)
    Statement(c_,
              "UPDATE experiment_shards SET status = 'FAILED', status_detail = 'interrupted', ended_at = ? "
              "WHERE experiment_id = ? AND shard_index = ? AND status = 'RUNNING'")
        .bind(1, utc_now_iso8601())
        .bind(2, experiment)
        .bind(3, index)
        .run();
  return int(dead.size());
}

int Store::schema_version() {
  std::lock_guard lock(mutex_);
  Statement q(c_, "SELECT max(version) FROM schema_version");
  return q.step() ? int(q.int64(0)) : 0;
}

std::int64_t Store::put_model(const std::string& name, const std::string& source, const json& body) {
  std::lock_guard lock(mutex_);
  Transaction tx(c_);
  const std::string text = body.dump();
  int latest = 0;
  {
    Statement q(c_, "SELECT id, version, body FROM models WHERE name = ? ORDER BY version DESC LIMIT 1");
    q.bind(1, name);
    if (q.step()) {
      if (json::parse(q.text(2)) == body) return q.int64(0);  // unchanged: same version
      latest = int(q.int64(1));
    }
  }
  const std::int64_t id =
      Statement(c_, "INSERT INTO models (name, version, source, body, created_at) VALUES (?, ?, ?, ?, ?) RETURNING id")
          .bind(1, name)
          .bind(2, latest + 1)
          .bind(3, source)
          .bind(4, text)
          .bind(5, utc_now_iso8601())
          .returning_id();
  tx.commit();
  return id;
}

std::vector<ModelRecord> Store::models() {
  Reader reader(*this);  // a read connection of its own: reads run beside writes (WAL)
  Connection& c = *reader;
  std::vector<ModelRecord> out;
  Statement q(c, "SELECT id, name, version, source, created_at FROM models ORDER BY name, version");
  while (q.step()) out.push_back({q.int64(0), q.text(1), int(q.int64(2)), q.text(3), q.text(4), nullptr});
  return out;
}

std::optional<ModelRecord> Store::model(std::int64_t id) {
  Reader reader(*this);  // a read connection of its own: reads run beside writes (WAL)
  Connection& c = *reader;
  Statement q(c, "SELECT id, name, version, source, created_at, body FROM models WHERE id = ?");
  q.bind(1, id);
  if (!q.step()) return std::nullopt;
  return ModelRecord{q.int64(0), q.text(1), int(q.int64(2)), q.text(3), q.text(4), json::parse(q.text(5))};
}

std::optional<ModelRecord> Store::latest_model(const std::string& name) {
  Reader reader(*this);
  Statement q(*reader,
              "SELECT id, name, version, source, created_at, body FROM models WHERE name = ? ORDER BY version DESC "
              "LIMIT 1");
  q.bind(1, name);
  if (!q.step()) return std::nullopt;
  return ModelRecord{q.int64(0), q.text(1), int(q.int64(2)), q.text(3), q.text(4), json::parse(q.text(5))};
}

std::optional<Store::PolicyRecord> Store::policy(std::int64_t model_id, const std::string& task,
                                                 const std::string& solver) {
  std::lock_guard lock(mutex_);
  Statement q(c_, "SELECT id, lower, upper, body FROM policies WHERE model_id = ? AND task = ? AND solver = ?");
  q.bind(1, model_id).bind(2, task).bind(3, solver);
  if (!q.step()) return std::nullopt;
  return PolicyRecord{q.int64(0), q.real(1), q.real(2), json::parse(q.text(3))};
}

void Store::put_policy(std::int64_t model_id, const std::string& task, const std::string& solver, double lower,
                       double upper, const json& body) {
  std::lock_guard lock(mutex_);
  Statement(c_,
            "INSERT INTO policies (model_id, task, solver, lower, upper, body, created_at) "
            "VALUES (?, ?, ?, ?, ?, ?, ?) ON CONFLICT DO NOTHING")
      .bind(1, model_id)
      .bind(2, task)
      .bind(3, solver)
      .bind(4, lower)
      .bind(5, upper)
      .bind(6, body.dump())
      .bind(7, utc_now_iso8601())
      .run();
}

std::int64_t Store::put_skill_memory(const std::string& name, const json& body) {
  std::lock_guard lock(mutex_);
  return Statement(c_, "INSERT INTO skill_memories (name, body, created_at) VALUES (?, ?, ?) RETURNING id")
      .bind(1, name)
      .bind(2, body.dump())
      .bind(3, utc_now_iso8601())
      .returning_id();
}

std::optional<json> Store::latest_skill_memory(const std::string& name) {
  std::lock_guard lock(mutex_);
  Statement q(c_, "SELECT body FROM skill_memories WHERE name = ? ORDER BY id DESC LIMIT 1");
  q.bind(1, name);
  if (!q.step()) return std::nullopt;
  return json::parse(q.text(0));
}

int Store::skill_memory_versions(const std::string& name) {
  std::lock_guard lock(mutex_);
  Statement q(c_, "SELECT COUNT(*) FROM skill_memories WHERE name = ?");
  q.bind(1, name);
  q.step();
  return int(q.int64(0));
}

std::int64_t Store::begin_experiment(const std::string& name, const json& parameters) {
  std::lock_guard lock(mutex_);
  return Statement(c_,
                   "INSERT INTO experiments (name, parameters, status, created_at) VALUES (?, ?, 'RUNNING', ?) "
                   "RETURNING id")
      .bind(1, name)
      .bind(2, parameters.dump())
      .bind(3, utc_now_iso8601())
      .returning_id();
}

void Store::finish_experiment(std::int64_t id, RunStatus status, const json& summary) {
  std::lock_guard lock(mutex_);
  Statement(c_, "UPDATE experiments SET status = ?, summary = ?, ended_at = ? WHERE id = ?")
      .bind(1, to_string(status))
      .bind(2, summary.dump())
      .bind(3, utc_now_iso8601())
      .bind(4, id)
      .run();
}

std::optional<ExperimentRecord> Store::experiment(std::int64_t id) {
  Reader reader(*this);
  Statement q(*reader, std::string("SELECT ") + kExperimentColumns + " FROM experiments e WHERE e.id = ?");
  q.bind(1, id);
  if (!q.step()) return std::nullopt;
  return read_experiment(q);
}

ExperimentPage Store::experiments(const std::optional<std::string>& name, int page_size,
                                  const std::optional<std::string>& page_token) {
  const std::string print = fingerprint({name});
  const std::int64_t before = page_token ? decode_token('e', *page_token, print) : INT64_MAX;
  Reader reader(*this);
  Statement q(*reader, std::string("SELECT ") + kExperimentColumns +
                           " FROM experiments e WHERE e.id < ?1 AND (?2 IS NULL OR e.name = ?2) ORDER BY e.id DESC "
                           "LIMIT ?3");
  q.bind(1, before).bind(2, name).bind(3, std::int64_t(page_size) + 1);
  ExperimentPage page;
  while (q.step()) page.experiments.push_back(read_experiment(q));
  if (int(page.experiments.size()) > page_size) {
    page.experiments.pop_back();
    page.next_page_token = encode_token('e', page.experiments.back().id, print);
  }
  return page;
}

std::int64_t Store::join_experiment(const std::string& key, const std::string& name, const json& parameters) {
  std::lock_guard lock(mutex_);
  Transaction tx(c_);
  {
    Statement q(c_, "SELECT id, name, parameters FROM experiments WHERE key = ?");
    q.bind(1, key);
    if (q.step()) {
      if (q.text(1) != name || json::parse(q.text(2)) != parameters)
        throw DbError("experiment key '" + key + "' belongs to experiment " + std::to_string(q.int64(0)) + " (" +
                      q.text(1) + ") with other parameters: " + q.text(2));
      return q.int64(0);
    }
  }
  const std::int64_t id = Statement(c_,
                                    "INSERT INTO experiments (name, parameters, status, created_at, key) "
                                    "VALUES (?, ?, 'RUNNING', ?, ?) RETURNING id")
                              .bind(1, name)
                              .bind(2, parameters.dump())
                              .bind(3, utc_now_iso8601())
                              .bind(4, key)
                              .returning_id();
  tx.commit();
  return id;
}

Store::ShardClaim Store::claim_shard(std::int64_t experiment_id, int index, int count) {
  if (count < 1 || index < 0 || index >= count)
    throw std::invalid_argument("shard " + std::to_string(index) + " of " + std::to_string(count) + " does not exist");
  std::lock_guard lock(mutex_);
  Transaction tx(c_);
  {
    Statement q(c_, "SELECT DISTINCT shard_count FROM experiment_shards WHERE experiment_id = ?");
    q.bind(1, experiment_id);
    while (q.step())
      if (q.int64(0) != count)
        throw DbError("experiment " + std::to_string(experiment_id) + " is split into " + std::to_string(q.int64(0)) +
                      " shards, not " + std::to_string(count));
  }
  {
    Statement q(c_,
                "SELECT status, host, runner_pid, runner FROM experiment_shards WHERE experiment_id = ? AND "
                "shard_index = ?");
    q.bind(1, experiment_id).bind(2, index);
    if (q.step()) {
      const std::string status = q.text(0);
      if (status == "SUCCEEDED") return ShardClaim::AlreadyDone;
      if (status == "RUNNING" && (q.text(1) != this_host() || runner_alive(q.int64(2), opt_text(q, 3))))
        throw DbError("shard " + std::to_string(index) + "/" + std::to_string(count) + " of experiment " +
                      std::to_string(experiment_id) + " is running on " + q.text(1) + " (pid " +
                      std::to_string(q.int64(2)) + ")");
    }
  }
  // What a failed or interrupted attempt left goes (its steps and frames with it): the shard
  // runs again from its first trial, so no place ends up with two trials.
  Statement(c_, "DELETE FROM trials WHERE experiment_id = ? AND trial_index % ? = ?")
      .bind(1, experiment_id)
      .bind(2, count)
      .bind(3, index)
      .run();
  Statement(c_, "DELETE FROM experiment_shards WHERE experiment_id = ? AND shard_index = ?")
      .bind(1, experiment_id)
      .bind(2, index)
      .run();
  Statement(c_,
            "INSERT INTO experiment_shards (experiment_id, shard_index, shard_count, status, host, runner_pid, runner, "
            "started_at) VALUES (?, ?, ?, 'RUNNING', ?, ?, ?, ?)")
      .bind(1, experiment_id)
      .bind(2, index)
      .bind(3, count)
      .bind(4, this_host())
      .bind(5, std::int64_t(getpid()))
      .bind(6, process_identity(getpid()))
      .bind(7, utc_now_iso8601())
      .run();
  Statement(c_, "UPDATE experiments SET status = 'RUNNING', ended_at = NULL WHERE id = ?").bind(1, experiment_id).run();
  tx.commit();
  return ShardClaim::Claimed;
}

std::optional<std::vector<json>> Store::finish_shard(std::int64_t experiment_id, int index, RunStatus status,
                                                     const std::optional<std::string>& detail, const json& summary) {
  std::lock_guard lock(mutex_);
  Transaction tx(c_);
  Statement q(c_,
              "UPDATE experiment_shards SET status = ?, status_detail = ?, summary = ?, ended_at = ? "
              "WHERE experiment_id = ? AND shard_index = ?");
  q.bind(1, to_string(status)).bind(2, detail);
  if (summary.is_null())
    q.bind(3, nullptr);
  else
    q.bind(3, summary.dump());
  q.bind(4, utc_now_iso8601()).bind(5, experiment_id).bind(6, index).run();
  std::optional<std::vector<json>> all = completed_shards(c_, experiment_id);
  if (status != RunStatus::Succeeded)
    Statement(c_, "UPDATE experiments SET status = 'FAILED', ended_at = ? WHERE id = ?")
        .bind(1, utc_now_iso8601())
        .bind(2, experiment_id)
        .run();
  tx.commit();
  return all;
}

std::optional<std::vector<json>> Store::completed_shards(Connection& c, std::int64_t experiment_id) {
  std::optional<std::vector<json>> all = std::vector<json>{};
  int count = 0;
  Statement r(c,
              "SELECT shard_count, status, summary FROM experiment_shards WHERE experiment_id = ? "
              "ORDER BY shard_index");
  r.bind(1, experiment_id);
  while (r.step()) {
    count = int(r.int64(0));
    if (r.text(1) != "SUCCEEDED" || r.is_null(2))
      all.reset();
    else if (all)
      all->push_back(json::parse(r.text(2)));
  }
  if (all && (count == 0 || int(all->size()) != count)) all.reset();
  return all;
}

std::optional<std::vector<json>> Store::completed_shards(std::int64_t experiment_id) {
  Reader reader(*this);
  return completed_shards(*reader, experiment_id);
}

std::optional<ExperimentRecord> Store::experiment_by_key(const std::string& key) {
  Reader reader(*this);
  Statement q(*reader, std::string("SELECT ") + kExperimentColumns + " FROM experiments e WHERE e.key = ?");
  q.bind(1, key);
  if (!q.step()) return std::nullopt;
  return read_experiment(q);
}

std::int64_t Store::add_sweep(const std::string& name, const json& spec, const std::string& engine) {
  std::lock_guard lock(mutex_);
  return Statement(c_,
                   "INSERT INTO sweeps (name, spec, engine, jobs, created_at) VALUES (?, ?, ?, '[]', ?) RETURNING id")
      .bind(1, name)
      .bind(2, spec.dump())
      .bind(3, engine)
      .bind(4, utc_now_iso8601())
      .returning_id();
}

void Store::add_sweep_job(std::int64_t sweep_id, const std::string& job) {
  std::lock_guard lock(mutex_);
  Transaction tx(c_);
  json jobs = json::array();
  {
    Statement q(c_, "SELECT jobs FROM sweeps WHERE id = ?");
    q.bind(1, sweep_id);
    if (!q.step()) throw DbError("no sweep " + std::to_string(sweep_id));
    jobs = json::parse(q.text(0));
  }
  jobs.push_back(job);
  Statement(c_, "UPDATE sweeps SET jobs = ? WHERE id = ?").bind(1, jobs.dump()).bind(2, sweep_id).run();
  tx.commit();
}

std::optional<SweepRecord> Store::sweep(std::int64_t id) {
  Reader reader(*this);
  Statement q(*reader, "SELECT id, name, spec, engine, jobs, created_at FROM sweeps WHERE id = ?");
  q.bind(1, id);
  if (!q.step()) return std::nullopt;
  return SweepRecord{q.int64(0), q.text(1), json::parse(q.text(2)), q.text(3), json::parse(q.text(4)), q.text(5)};
}

std::vector<SweepRecord> Store::sweeps(int limit) {
  Reader reader(*this);
  Statement q(*reader, "SELECT id, name, spec, engine, jobs, created_at FROM sweeps ORDER BY id DESC LIMIT ?");
  q.bind(1, limit);
  std::vector<SweepRecord> out;
  while (q.step())
    out.push_back({q.int64(0), q.text(1), json::parse(q.text(2)), q.text(3), json::parse(q.text(4)), q.text(5)});
  return out;
}

std::vector<ShardRecord> Store::shards(std::int64_t experiment_id) {
  Reader reader(*this);
  Statement q(*reader,
              "SELECT h.shard_index, h.shard_count, h.status, h.status_detail, h.host, h.started_at, h.ended_at, "
              "h.summary, (SELECT count(*) FROM trials t WHERE t.experiment_id = h.experiment_id AND "
              "t.trial_index % h.shard_count = h.shard_index) FROM experiment_shards h WHERE h.experiment_id = ? "
              "ORDER BY h.shard_index");
  q.bind(1, experiment_id);
  std::vector<ShardRecord> out;
  while (q.step())
    out.push_back({int(q.int64(0)), int(q.int64(1)), parse_run_status(q.text(2)).value_or(RunStatus::Failed),
                   opt_text(q, 3), q.text(4), q.text(5), opt_text(q, 6),
                   q.is_null(7) ? json(nullptr) : json::parse(q.text(7)), q.int64(8)});
  return out;
}

std::vector<TrialRecord> Store::experiment_trials(std::int64_t experiment_id) {
  Reader reader(*this);
  Statement q(*reader, std::string("SELECT ") + kTrialColumns +
                           " FROM trials t WHERE t.experiment_id = ? ORDER BY t.trial_index IS NULL, t.trial_index, "
                           "t.id");
  q.bind(1, experiment_id);
  std::vector<TrialRecord> out;
  while (q.step()) out.push_back(read_trial(q));
  return out;
}

std::int64_t Store::begin_trial(const NewTrial& t) {
  if (t.root_seed > std::uint64_t(INT64_MAX)) throw std::invalid_argument("root_seed must be below 2^63");
  std::lock_guard lock(mutex_);
  Statement q(c_,
              "INSERT INTO trials (experiment_id, model_id, scenario, planner, parameters, root_seed, git_version, "
              "host, runner_pid, runner, status, started_at, trial_index) "
              "VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, 'RUNNING', ?, ?) RETURNING id");
  q.bind(1, t.experiment_id).bind(2, t.model_id);
  q.bind(3, t.scenario)
      .bind(4, t.planner)
      .bind(5, t.parameters.dump())
      .bind(6, std::int64_t(t.root_seed))
      .bind(7, t.git_version)
      .bind(8, t.host.empty() ? this_host() : t.host)
      .bind(9, std::int64_t(getpid()))
      .bind(10, process_identity(getpid()))
      .bind(11, utc_now_iso8601())
      .bind(12, t.trial_index ? std::optional<std::int64_t>(*t.trial_index) : std::nullopt);
  return q.returning_id();
}

void Store::append_step(std::int64_t trial_id, int index, const std::optional<std::string>& action, const json& data) {
  std::lock_guard lock(mutex_);
  Statement(c_, "INSERT INTO trial_steps (trial_id, step_index, action, data, created_at) VALUES (?, ?, ?, ?, ?)")
      .bind(1, trial_id)
      .bind(2, index)
      .bind(3, action)
      .bind(4, data.dump())
      .bind(5, utc_now_iso8601())
      .run();
}

void Store::finish_trial(std::int64_t trial_id, RunStatus status, const std::optional<std::string>& detail,
                         const json& result) {
  std::lock_guard lock(mutex_);
  Statement q(c_, "UPDATE trials SET status = ?, status_detail = ?, result = ?, ended_at = ? WHERE id = ?");
  q.bind(1, to_string(status)).bind(2, detail);
  if (result.is_null())
    q.bind(3, nullptr);
  else
    q.bind(3, result.dump());
  q.bind(4, utc_now_iso8601()).bind(5, trial_id).run();
}

std::optional<TrialRecord> Store::trial(std::int64_t id) {
  Reader reader(*this);  // a read connection of its own: reads run beside writes (WAL)
  Connection& c = *reader;
  Statement q(c, std::string("SELECT ") + kTrialColumns + " FROM trials t WHERE t.id = ?");
  q.bind(1, id);
  if (!q.step()) return std::nullopt;
  return read_trial(q);
}

TrialPage Store::trials(const TrialFilter& f, int page_size, const std::optional<std::string>& page_token) {
  const std::int64_t before = page_token ? decode_token('t', *page_token, filter_fingerprint(f)) : INT64_MAX;
  Reader reader(*this);  // a read connection of its own: reads run beside writes (WAL)
  Connection& c = *reader;
  // Optional filters as "(? IS NULL OR col = ?)": one fixed statement, every value bound.
  Statement q(c, std::string("SELECT ") + kTrialColumns +
                     " FROM trials t WHERE t.id < ?1 AND (?2 IS NULL OR t.scenario = ?2) AND "
                     "(?3 IS NULL OR t.planner = ?3) AND (?4 IS NULL OR t.status = ?4) AND "
                     "(?5 IS NULL OR t.experiment_id = ?5) ORDER BY t.id DESC LIMIT ?6");
  q.bind(1, before).bind(2, f.scenario).bind(3, f.planner);
  q.bind(4, f.status ? std::optional<std::string>(std::string(to_string(*f.status))) : std::nullopt);
  q.bind(5, f.experiment_id).bind(6, std::int64_t(page_size) + 1);
  TrialPage page;
  while (q.step()) page.trials.push_back(read_trial(q));
  if (int(page.trials.size()) > page_size) {
    page.trials.pop_back();
    page.next_page_token = encode_token('t', page.trials.back().id, filter_fingerprint(f));
  }
  return page;
}

std::vector<StepRecord> Store::steps(std::int64_t trial_id) {
  Reader reader(*this);  // a read connection of its own: reads run beside writes (WAL)
  Connection& c = *reader;
  Statement q(c, "SELECT step_index, action, data, created_at FROM trial_steps WHERE trial_id = ? ORDER BY step_index");
  q.bind(1, trial_id);
  std::vector<StepRecord> out;
  while (q.step()) out.push_back({int(q.int64(0)), opt_text(q, 1), json::parse(q.text(2)), q.text(3)});
  return out;
}

void Store::append_frames(std::int64_t trial_id, const std::vector<FrameRecord>& frames) {
  if (frames.empty()) return;
  std::lock_guard lock(mutex_);
  Transaction tx(c_);
  Statement q(c_,
              "INSERT INTO trial_frames (trial_id, frame_index, step_index, sim_time_s, jpeg, tags, scene) "
              "VALUES (?, ?, ?, ?, ?, ?, ?)");
  for (const FrameRecord& f : frames) {
    q.bind(1, trial_id)
        .bind(2, f.frame_index)
        .bind(3, f.step_index)
        .bind(4, f.sim_time_s)
        .bind_blob(5, f.jpeg)
        .bind(6, f.tags.dump())
        .bind(7, f.scene.dump())
        .run();
    q.reset();
  }
  tx.commit();
}

std::vector<FrameRecord> Store::frames(std::int64_t trial_id) {
  Reader reader(*this);
  Connection& c = *reader;
  Statement q(c,
              "SELECT frame_index, step_index, sim_time_s, jpeg, tags, scene FROM trial_frames WHERE trial_id = ? "
              "ORDER BY frame_index");
  q.bind(1, trial_id);
  std::vector<FrameRecord> out;
  while (q.step())
    out.push_back(
        {int(q.int64(0)), int(q.int64(1)), q.real(2), q.blob(3), json::parse(q.text(4)), json::parse(q.text(5))});
  return out;
}

std::int64_t Store::frame_count(std::int64_t trial_id) {
  Reader reader(*this);
  Connection& c = *reader;
  Statement q(c, "SELECT count(*) FROM trial_frames WHERE trial_id = ?");
  q.bind(1, trial_id);
  q.step();
  return q.int64(0);
}

namespace {

TaskRow task_row(const Statement& q) {
  TaskRow t;
  t.id = q.int64(0);
  t.kind = q.text(1);
  t.request = json::parse(q.text(2));
  t.status = q.text(3);
  if (!q.is_null(4)) t.trial_id = q.int64(4);
  t.progress = json::parse(q.text(5));
  t.error = json::parse(q.text(6));
  t.result = json::parse(q.text(7));
  t.created_at = q.text(8);
  if (!q.is_null(9)) t.started_at = q.text(9);
  if (!q.is_null(10)) t.ended_at = q.text(10);
  return t;
}

constexpr const char* kTaskColumns =
    "SELECT id, kind, request, status, trial_id, progress, error, result, created_at, started_at, ended_at FROM tasks ";

}  // namespace

std::int64_t Store::add_task(const TaskRow& t) {
  std::lock_guard lock(mutex_);
  return Statement(c_,
                   "INSERT INTO tasks (kind, request, status, progress, error, result, created_at) "
                   "VALUES (?, ?, ?, ?, ?, ?, ?) RETURNING id")
      .bind(1, t.kind)
      .bind(2, t.request.dump())
      .bind(3, t.status)
      .bind(4, t.progress.dump())
      .bind(5, t.error.dump())
      .bind(6, t.result.dump())
      .bind(7, t.created_at)
      .returning_id();
}

void Store::update_task(const TaskRow& t) {
  std::lock_guard lock(mutex_);
  Statement q(c_,
              "UPDATE tasks SET status = ?, trial_id = ?, progress = ?, error = ?, result = ?, started_at = ?, "
              "ended_at = ? WHERE id = ?");
  q.bind(1, t.status);
  if (t.trial_id)
    q.bind(2, *t.trial_id);
  else
    q.bind(2, nullptr);
  q.bind(3, t.progress.dump()).bind(4, t.error.dump()).bind(5, t.result.dump());
  q.bind(6, t.started_at).bind(7, t.ended_at).bind(8, t.id).run();
}

std::optional<TaskRow> Store::task(std::int64_t id) {
  Reader reader(*this);  // a read connection of its own: reads run beside writes (WAL)
  Connection& c = *reader;
  Statement q(c, std::string(kTaskColumns) + "WHERE id = ?");
  q.bind(1, id);
  if (!q.step()) return std::nullopt;
  return task_row(q);
}

std::vector<TaskRow> Store::tasks(int limit) {
  Reader reader(*this);  // a read connection of its own: reads run beside writes (WAL)
  Connection& c = *reader;
  Statement q(c, std::string(kTaskColumns) + "ORDER BY id DESC LIMIT ?");
  q.bind(1, limit);
  std::vector<TaskRow> out;
  while (q.step()) out.push_back(task_row(q));
  return out;
}

std::vector<TaskRow> Store::recover_tasks(const json& error) {
  std::lock_guard lock(mutex_);
  Transaction tx(c_);
  Statement(c_, "UPDATE tasks SET status = 'FAILED', error = ?, ended_at = ? WHERE status = 'RUNNING'")
      .bind(1, error.dump())
      .bind(2, utc_now_iso8601())
      .run();
  std::vector<TaskRow> queued;
  {
    Statement q(c_, std::string(kTaskColumns) + "WHERE status = 'QUEUED' ORDER BY id");
    while (q.step()) queued.push_back(task_row(q));
  }
  tx.commit();
  return queued;
}

}  // namespace aspectlab::db
