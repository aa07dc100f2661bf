#include "app/sweep.hpp"

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <set>
#include <sstream>

#include "app/experiment_shards.hpp"
#include "core/util/json_reader.hpp"

namespace aspectlab::app {

using nlohmann::json;
namespace fs = std::filesystem;

namespace {

std::string value_text(const json& v) { return v.is_string() ? v.get<std::string>() : v.dump(); }

std::string this_binary() {
  std::error_code ec;
  const fs::path p = fs::read_symlink("/proc/self/exe", ec);
  if (ec) throw std::runtime_error("sweep: cannot find this program's path (/proc/self/exe): " + ec.message());
  return p.string();
}

std::string shell_quoted(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

// The grid's points: every combination of its fields' values, fields by name.
std::vector<json> grid_points(const json& grid) {
  std::vector<json> points = {json::object()};
  for (const auto& [field, values] : grid.items()) {
    std::vector<json> next;
    for (const json& p : points)
      for (const json& v : values) {
        json q = p;
        q[field] = v;
        next.push_back(q);
      }
    points = std::move(next);
  }
  return points;
}

std::string learned_model_name(std::int64_t sweep_id, const std::string& scene, std::int64_t seed) {
  return "sweep-" + std::to_string(sweep_id) + "-" + scene + "-s" + std::to_string(seed);
}

// "learn:SCENE/SEED" -> (scene, seed), or nullopt for any other value.
std::optional<std::pair<std::string, std::int64_t>> learn_reference(const json& v) {
  if (!v.is_string()) return std::nullopt;
  const std::string s = v.get<std::string>();
  const auto slash = s.rfind('/');
  if (!s.starts_with("learn:") || slash == std::string::npos || slash < 7) return std::nullopt;
  try {
    std::size_t used = 0;
    const std::string seed = s.substr(slash + 1);
    const long long n = std::stoll(seed, &used);
    if (used != seed.size() || n < 0) return std::nullopt;
    return std::pair{s.substr(6, slash - 6), std::int64_t(n)};
  } catch (const std::exception&) { return std::nullopt; }
}

std::string point_text(const json& point) {
  std::string s;
  for (const auto& [field, v] : point.items()) s += (s.empty() ? "" : ",") + field + "=" + value_text(v);
  return s.empty() ? "-" : s;
}

// A child process running `argv`, its stdout and stderr into files.
pid_t spawn(const std::vector<std::string>& argv, const fs::path& out, const fs::path& err) {
  const pid_t pid = fork();
  if (pid < 0) throw std::runtime_error("sweep: fork failed");
  if (pid == 0) {
    const int o = ::open(out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int e = ::open(err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (o >= 0) dup2(o, STDOUT_FILENO);
    if (e >= 0) dup2(e, STDERR_FILENO);
    std::vector<char*> c;
    std::vector<std::string> args = argv;
    for (auto& a : args) c.push_back(a.data());
    c.push_back(nullptr);
    execv(c[0], c.data());
    _exit(127);
  }
  return pid;
}

// What a command prints, or nullopt when it cannot run or fails.
std::optional<std::string> output_of(const std::string& command) {
  FILE* p = popen((command + " 2>/dev/null").c_str(), "r");
  if (!p) return std::nullopt;
  std::string out;
  char buf[4096];
  std::size_t n;
  while ((n = fread(buf, 1, sizeof buf, p)) > 0) out.append(buf, n);
  const int st = pclose(p);
  if (!WIFEXITED(st) || WEXITSTATUS(st) != 0) return std::nullopt;
  return out;
}

fs::path sweep_dir(const SweepOptions& o, std::int64_t id) { return fs::path(o.out) / ("sweep-" + std::to_string(id)); }

// Runs the tasks on this machine, `workers` at a time; true if every one exited 0.
bool run_batch(const SweepOptions& o, std::int64_t id, const std::vector<SweepTask>& tasks) {
  const fs::path logs = sweep_dir(o, id) / "logs";
  fs::create_directories(logs);
  const std::string binary = this_binary();
  std::map<pid_t, const SweepTask*> running;
  std::size_t next = 0, done = 0;
  std::vector<int> failed;
  while (done < tasks.size()) {
    while (next < tasks.size() && int(running.size()) < std::max(1, o.workers)) {
      const SweepTask& t = tasks[next++];
      std::vector<std::string> argv = {binary};
      for (std::string& a : t.arguments(o.db, o.data_dir)) argv.push_back(std::move(a));
      const std::string stem = "task-" + std::to_string(t.index);
      running[spawn(argv, logs / (stem + ".out"), logs / (stem + ".err"))] = &t;
    }
    int status = 0;
    const pid_t pid = waitpid(-1, &status, 0);
    const auto it = running.find(pid);
    if (it == running.end()) continue;
    const SweepTask& t = *it->second;
    running.erase(it);
    ++done;
    const bool ok = WIFEXITED(status) && WEXITSTATUS(status) == 0;
    if (!ok) failed.push_back(t.index);
    std::fprintf(stderr, "sweep %lld: task %d (%s %s, shard %s) %s; %zu of %zu done\n", static_cast<long long>(id),
                 t.index, t.experiment.c_str(), t.point.c_str(), t.shard.text().c_str(), ok ? "succeeded" : "FAILED",
                 done, tasks.size());
  }
  if (!failed.empty()) {
    std::string list;
    for (int k : failed) list += (list.empty() ? "" : ",") + std::to_string(k);
    std::fprintf(stderr,
                 "sweep %lld: task(s) %s failed (logs in %s); run them again with: aspectlab sweep resubmit %lld\n",
                 static_cast<long long>(id), list.c_str(), logs.c_str(), static_cast<long long>(id));
  }
  return failed.empty();
}

// The learn steps first (the experiments may use what they learn), then the experiments.
bool run_locally(const SweepOptions& o, std::int64_t id, const std::vector<SweepTask>& tasks) {
  std::vector<SweepTask> learn, rest;
  for (const SweepTask& t : tasks) (t.learns ? learn : rest).push_back(t);
  if (!learn.empty() && !run_batch(o, id, learn)) {
    std::fprintf(stderr, "sweep %lld: a learn step failed; its experiments were not run\n", static_cast<long long>(id));
    return false;
  }
  return rest.empty() || run_batch(o, id, rest);
}

// Writes the array job's script: task k runs tasks[k]'s command.
fs::path write_slurm_script(const SweepOptions& o, const SweepSpec& spec, std::int64_t id,
                            const std::vector<SweepTask>& tasks) {
  const fs::path dir = fs::absolute(sweep_dir(o, id));
  fs::create_directories(dir / "logs");
  const fs::path script = dir / "sweep.sbatch";
  std::ofstream f(script);
  f << "#!/bin/bash\n"
    << "# aspectlab sweep " << id << " (" << spec.name << "): one array task per experiment shard.\n"
    << "# Written by `aspectlab sweep --engine slurm`; resubmit one task with `sbatch --array=K " << script.string()
    << "`\n# (or `aspectlab sweep resubmit " << id << "`).\n"
    << "#SBATCH --job-name=aspectlab-sweep-" << id << "\n"
    << "#SBATCH --array=0-" << tasks.size() - 1 << "\n"
    << "#SBATCH --ntasks=1\n"
    << "#SBATCH --cpus-per-task=" << spec.slurm.cpus_per_task << "\n"
    << "#SBATCH --mem=" << spec.slurm.mem_mb << "M\n"
    << "#SBATCH --time=" << spec.slurm.time_limit << "\n";
  if (spec.slurm.partition) f << "#SBATCH --partition=" << *spec.slurm.partition << "\n";
  f << "#SBATCH --output=" << (dir / "logs" / "task-%a.out").string() << "\n"
    << "#SBATCH --error=" << (dir / "logs" / "task-%a.err").string() << "\n"
    << "set -euo pipefail\n"
    << "case \"$SLURM_ARRAY_TASK_ID\" in\n";
  const std::string binary = this_binary();
  for (const SweepTask& t : tasks) {
    f << "  " << t.index << ") exec " << shell_quoted(binary);
    for (const std::string& a : t.arguments(o.db, o.data_dir)) f << ' ' << shell_quoted(a);
    f << " ;;\n";
  }
  f << "  *) echo \"aspectlab sweep " << id << ": no task $SLURM_ARRAY_TASK_ID\" >&2; exit 2 ;;\nesac\n";
  f.close();
  fs::permissions(script, fs::perms::owner_all | fs::perms::group_read | fs::perms::others_read);
  return script;
}

std::optional<std::string> submit(const fs::path& script, const std::string& array,
                                  const std::optional<std::string>& after = std::nullopt) {
  const std::string dependency = after ? " --dependency=afterok:" + *after : "";
  const auto out = output_of("sbatch --parsable --array=" + array + dependency + " " + shell_quoted(script.string()));
  if (!out) return std::nullopt;
  std::string job = out->substr(0, out->find_first_of(";\n"));
  return job.empty() ? std::nullopt : std::optional(job);
}

std::string task_list(const std::vector<SweepTask>& tasks) {
  std::string s;
  for (const SweepTask& t : tasks) s += (s.empty() ? "" : ",") + std::to_string(t.index);
  return s;
}

SweepSpec stored_spec(const db::SweepRecord& r) { return read_sweep(r.spec, "sweep " + std::to_string(r.id)); }

}  // namespace

std::vector<std::string> SweepTask::arguments(const std::string& db, const std::string& data_dir) const {
  std::vector<std::string> a = {"experiment", experiment};
  if (learns) a = {"learn"};
  const ExperimentSpec* spec = ExperimentRegistry::instance().find(experiment);
  for (const auto& [name, v] : parameters.items()) {
    const auto p = std::find_if(spec->parameters.begin(), spec->parameters.end(),
                                [&](const Parameter& q) { return q.name == name; });
    if (p->type == Parameter::Type::Flag) {
      if (v.get<bool>()) a.push_back(p->cli_name());
      continue;
    }
    a.push_back(p->cli_name());
    a.push_back(value_text(v));
  }
  if (!learns)
    for (const std::string& s : {std::string("--experiment-key"), key, std::string("--shard"), shard.text()})
      a.push_back(s);
  a.push_back("--db");
  a.push_back(db);
  if (!data_dir.empty()) {
    a.push_back("--data");
    a.push_back(data_dir);
  }
  return a;
}

SweepSpec read_sweep(const json& document, const std::string& source) {
  const JsonReader r(document, source);
  SweepSpec s;
  s.document = document;
  s.name = r.string("name");
  if (s.name.empty() || s.name.size() > 100) r.invalid("must be 1 to 100 characters", "name");
  std::set<std::pair<std::string, std::int64_t>> learned;  // (scene, seed) the learn step writes
  if (r.has("learn")) {
    for (std::size_t i = 0; i < r.count("learn"); ++i) {
      const JsonReader l = r.element("learn", i);
      const std::string scene = l.string("scene");
      if (scene.empty() || scene.find_first_not_of("abcdefghijklmnopqrstuvwxyz0123456789_-") != std::string::npos)
        l.invalid("must be a scene's name (a-z, 0-9, _ and -)", "scene");
      l.integer("episodes", 1, 1'000'000, 240);
      const json& seeds = l.raw("seeds");
      if (!seeds.is_array() || seeds.empty()) l.invalid("must be a non-empty array of seeds", "seeds");
      for (const json& s : seeds) {
        if (!s.is_number_integer() || s.get<std::int64_t>() < 0) l.invalid("must hold seeds (integers >= 0)", "seeds");
        learned.insert({scene, s.get<std::int64_t>()});
      }
      l.done();
    }
  }
  const std::size_t n = r.count("experiments");
  if (n == 0) r.invalid("must list at least one experiment", "experiments");
  for (std::size_t i = 0; i < n; ++i) {
    const JsonReader e = r.element("experiments", i);
    const std::string name = e.string("experiment");
    const ExperimentSpec* spec = ExperimentRegistry::instance().find(name);
    if (!spec) e.invalid("'" + name + "' is not a registered experiment", "experiment");
    if (!spec->merge) e.invalid("'" + name + "' does not run in shards (its trials are not independent)", "experiment");
    e.integer("shards", 1, 10'000, 1);
    const json parameters = e.has("parameters") ? e.raw("parameters") : json::object();
    if (!parameters.is_object()) e.fail("wrong_type", "must be an object", "parameters");
    json grid = json::object();
    if (e.has("grid")) {
      const JsonReader g = e.child("grid");
      for (const std::string& field : g.keys()) {
        const json& values = g.raw(field);
        if (!values.is_array() || values.empty()) g.invalid("must be a non-empty array of values", field);
        if (parameters.contains(field)) g.invalid("is also in parameters", field);
        grid[field] = values;
      }
    }
    for (const json& point : grid_points(grid)) {
      json given = parameters;
      given.update(point);
      if (given.contains("model") && given["model"].is_string() &&
          given["model"].get<std::string>().starts_with("learn:")) {
        const auto ref = learn_reference(given["model"]);
        if (!ref || !learned.contains(*ref))
          e.invalid("model " + given["model"].dump() + " names no learn step's scene and seed (learn:SCENE/SEED)",
                    "parameters");
      }
      try {
        ExperimentRegistry::read_parameters(*spec, given, false);
      } catch (const ParameterError& err) {
        e.invalid(std::string(err.what()) + " (grid point " + point_text(point) + ")", "parameters");
      }
    }
    e.done();
  }
  if (r.has("slurm")) {
    const JsonReader sl = r.child("slurm");
    if (sl.has("partition")) s.slurm.partition = sl.string("partition");
    s.slurm.cpus_per_task = int(sl.integer("cpus_per_task", 1, 1024, 1));
    s.slurm.mem_mb = int(sl.integer("mem_mb", 64, 4'000'000, 2048));
    s.slurm.time_limit = sl.string("time_limit", "01:00:00");
    sl.done();
  }
  r.done();
  return s;
}

std::vector<SweepTask> sweep_tasks(const SweepSpec& spec, std::int64_t sweep_id) {
  std::vector<SweepTask> tasks;
  for (const json& l : spec.document.value("learn", json::array())) {
    const std::string scene = l.at("scene");
    const int episodes = l.value("episodes", 240);
    for (const json& seed : l.at("seeds")) {
      const std::string name = learned_model_name(sweep_id, scene, seed.get<std::int64_t>());
      SweepTask t;
      t.index = int(tasks.size());
      t.learns = true;
      t.experiment = "learn";
      t.parameters = {{"scene", scene}, {"seed", seed}, {"episodes", episodes}, {"name", name}};
      t.point = "scene=" + scene + ",seed=" + seed.dump();
      t.key = name;
      tasks.push_back(std::move(t));
    }
  }
  const json& experiments = spec.document.at("experiments");
  for (std::size_t i = 0; i < experiments.size(); ++i) {
    const json& e = experiments[i];
    const int shards = e.value("shards", 1);
    const json parameters = e.value("parameters", json::object());
    for (const json& point : grid_points(e.value("grid", json::object()))) {
      json given = parameters;
      given.update(point);
      if (const auto ref = given.contains("model") ? learn_reference(given["model"]) : std::nullopt)
        given["model"] = "stored:" + learned_model_name(sweep_id, ref->first, ref->second);
      const std::string key = "sweep-" + std::to_string(sweep_id) + "/" + std::to_string(i) + "/" + point_text(point);
      for (int k = 0; k < shards; ++k)
        tasks.push_back({int(tasks.size()), false, e.at("experiment").get<std::string>(), given, point_text(point), key,
                         Shard{k, shards}});
    }
  }
  return tasks;
}

int run_sweep(const SweepOptions& o) {
  json document;
  {
    std::ifstream in(o.file);
    if (!in) {
      std::fprintf(stderr, "aspectlab: sweep: cannot read %s\n", o.file.c_str());
      return 2;
    }
    try {
      document = json::parse(in);
    } catch (const json::parse_error& e) {
      std::fprintf(stderr, "aspectlab: sweep: %s: %s\n", o.file.c_str(), e.what());
      return 2;
    }
  }
  SweepSpec spec;
  try {
    spec = read_sweep(document, o.file);
  } catch (const JsonReadError& e) {
    std::fprintf(stderr, "aspectlab: sweep: %s\n", e.what());
    return 2;
  }
  if (o.engine != "local" && o.engine != "slurm") {
    std::fprintf(stderr, "aspectlab: sweep: --engine must be local or slurm, got '%s'\n", o.engine.c_str());
    return 2;
  }
  db::Store store(o.db);
  const std::int64_t id = store.add_sweep(spec.name, document, o.engine);
  const std::vector<SweepTask> tasks = sweep_tasks(spec, id);
  std::fprintf(stderr, "sweep %lld (%s): %zu task(s) into %s\n", static_cast<long long>(id), spec.name.c_str(),
               tasks.size(), db::printable_location(o.db).c_str());
  if (o.engine == "local") {
    const bool ok = run_locally(o, id, tasks);
    std::printf("%lld\n", static_cast<long long>(id));
    return ok ? 0 : 1;
  }
  const fs::path script = write_slurm_script(o, spec, id, tasks);
  std::vector<SweepTask> learn, rest;
  for (const SweepTask& t : tasks) (t.learns ? learn : rest).push_back(t);
  // The learn steps as one array job, the experiments as another that starts once all of it succeeded.
  std::optional<std::string> learn_job, job;
  if (!learn.empty()) {
    learn_job = submit(script, task_list(learn));
    if (learn_job) store.add_sweep_job(id, *learn_job);
  }
  if (learn.empty() || learn_job) job = submit(script, task_list(rest), learn_job);
  if (!job) {
    std::fprintf(stderr, "aspectlab: sweep %lld: sbatch refused %s (is Slurm reachable? SLURM_CONF)\n",
                 static_cast<long long>(id), script.c_str());
    return 1;
  }
  store.add_sweep_job(id, *job);
  if (learn_job)
    std::fprintf(stderr, "sweep %lld: the learn steps are Slurm array job %s; the experiments wait for it\n",
                 static_cast<long long>(id), learn_job->c_str());
  std::fprintf(stderr,
               "sweep %lld: submitted as Slurm array job %s (%zu tasks, script %s); follow it with "
               "aspectlab sweep status %lld --db ...\n",
               static_cast<long long>(id), job->c_str(), tasks.size(), script.c_str(), static_cast<long long>(id));
  std::printf("%lld\n", static_cast<long long>(id));
  return 0;
}

namespace {

// The scheduler's view: array task index -> state (PENDING, RUNNING, ...), over every job.
std::map<int, std::string> queued_states(const json& jobs) {
  std::map<int, std::string> out;
  if (jobs.empty()) return out;
  std::string list;
  for (const json& j : jobs) list += (list.empty() ? "" : ",") + j.get<std::string>();
  const auto text = output_of("squeue -h -r -j " + list + " -o '%i %T'");
  if (!text) return out;
  std::istringstream lines(*text);
  std::string id, state;
  while (lines >> id >> state) {
    const auto under = id.find('_');
    if (under == std::string::npos) continue;
    try {
      out[std::stoi(id.substr(under + 1))] = state;
    } catch (const std::exception&) {}
  }
  return out;
}

// Each stored model name's newest version (one listing, without the bodies).
std::map<std::string, std::int64_t> latest_model_ids(db::Store& store) {
  std::map<std::string, std::int64_t> ids;
  for (const db::ModelRecord& m : store.models()) ids[m.name] = m.id;  // by name, then version
  return ids;
}

json task_states(db::Store& store, const db::SweepRecord& r, const std::vector<SweepTask>& tasks,
                 const std::map<std::string, std::int64_t>& models) {
  const std::map<int, std::string> queued = r.engine == "slurm" ? queued_states(r.jobs) : std::map<int, std::string>{};
  std::map<std::string, std::vector<db::ShardRecord>> shards_of;
  json out = json::array();
  for (const SweepTask& t : tasks) {
    if (!t.learns && !shards_of.contains(t.key)) {
      const auto e = store.experiment_by_key(t.key);
      shards_of[t.key] = e ? store.shards(e->id) : std::vector<db::ShardRecord>{};
    }
    std::string state = "not run";
    if (t.learns) {
      state = models.contains(t.key) ? "succeeded" : "not run";
      if (state == "not run" && queued.contains(t.index))
        state = queued.at(t.index) == "PENDING" ? "pending" : queued.at(t.index) == "RUNNING" ? "running" : "starting";
      out.push_back({{"task", t.index},
                     {"experiment", t.experiment},
                     {"point", t.point},
                     {"shard", "-"},
                     {"key", t.key},
                     {"state", state},
                     {"scheduler", queued.contains(t.index) ? json(queued.at(t.index)) : json(nullptr)}});
      continue;
    }
    for (const db::ShardRecord& s : shards_of[t.key])
      if (s.index == t.shard.index) {
        state = s.status == db::RunStatus::Succeeded ? "succeeded"
                : s.status == db::RunStatus::Running ? "running"
                                                     : "failed";
        if (s.status == db::RunStatus::Running && r.engine == "slurm" && !queued.contains(t.index)) state = "lost";
      }
    // Not run yet, or failed and submitted again: the scheduler's word.
    if ((state == "not run" || state == "failed") && queued.contains(t.index))
      state = queued.at(t.index) == "PENDING" ? "pending" : "starting";
    out.push_back({{"task", t.index},
                   {"experiment", t.experiment},
                   {"point", t.point},
                   {"shard", t.shard.text()},
                   {"key", t.key},
                   {"state", state},
                   {"scheduler", queued.contains(t.index) ? json(queued.at(t.index)) : json(nullptr)}});
  }
  return out;
}

}  // namespace

namespace {

// The sweep, or nullopt after saying that there is none.
std::optional<db::SweepRecord> find_sweep(db::Store& store, const SweepOptions& o, std::int64_t id, const char* verb) {
  auto r = store.sweep(id);
  if (!r)
    std::fprintf(stderr, "aspectlab: sweep %s: no sweep %lld in %s\n", verb, static_cast<long long>(id),
                 db::printable_location(o.db).c_str());
  return r;
}

}  // namespace

json sweep_report(db::Store& store, const db::SweepRecord& r) {
  const std::vector<SweepTask> tasks = sweep_tasks(stored_spec(r), r.id);
  const std::map<std::string, std::int64_t> model_ids = latest_model_ids(store);
  const json states = task_states(store, r, tasks, model_ids);
  std::map<std::string, int> counts;
  for (const json& s : states) ++counts[s["state"].get<std::string>()];
  json experiments = json::array();
  std::set<std::string> seen;
  json models = json::array();
  for (const SweepTask& t : tasks) {
    if (t.learns) {
      const auto m = model_ids.find(t.key);
      models.push_back(
          {{"name", t.key}, {"point", t.point}, {"model_id", m != model_ids.end() ? json(m->second) : json(nullptr)}});
      continue;
    }
    if (!seen.insert(t.key).second) continue;
    const auto e = store.experiment_by_key(t.key);
    json row = {{"key", t.key},      {"experiment", t.experiment},
                {"point", t.point},  {"experiment_id", nullptr},
                {"status", nullptr}, {"trials", 0},
                {"shards", nullptr}};
    if (e) {
      row["experiment_id"] = e->id;
      row["status"] = db::to_string(e->status);
      row["trials"] = e->trial_count;
      row["shards"] = shard_report(store, *e);
    }
    experiments.push_back(row);
  }
  return {{"sweep", r.id},      {"name", r.name},
          {"engine", r.engine}, {"created_at", r.created_at},
          {"jobs", r.jobs},     {"tasks", states},
          {"counts", counts},   {"finished", counts["succeeded"] == int(tasks.size())},
          {"models", models},   {"experiments", experiments}};
}

int sweep_status(const SweepOptions& o, std::int64_t sweep_id) {
  db::Store store(o.db);
  const auto r = find_sweep(store, o, sweep_id, "status");
  if (!r) return 1;
  const json report = sweep_report(store, *r);
  if (o.json) {
    std::cout << report.dump() << '\n';
    return 0;
  }
  const json& states = report["tasks"];
  const json& experiments = report["experiments"];
  const std::size_t total = states.size();
  std::string jobs;
  for (const json& j : r->jobs) jobs += (jobs.empty() ? "" : ", ") + j.get<std::string>();
  std::printf("sweep %lld (%s), engine %s%s\n", static_cast<long long>(r->id), r->name.c_str(), r->engine.c_str(),
              jobs.empty() ? "" : (", Slurm job(s) " + jobs).c_str());
  std::printf("%-5s %-18s %-24s %-6s %s\n", "task", "experiment", "point", "shard", "state");
  for (const json& s : states)
    std::printf("%-5d %-18s %-24s %-6s %s\n", s["task"].get<int>(), s["experiment"].get<std::string>().c_str(),
                s["point"].get<std::string>().c_str(), s["shard"].get<std::string>().c_str(),
                s["state"].get<std::string>().c_str());
  for (const json& m : report["models"])
    std::printf("learn %s: model %s\n", m["point"].get<std::string>().c_str(),
                m["model_id"].is_null()
                    ? "not yet stored"
                    : ("#" + m["model_id"].dump() + " (" + m["name"].get<std::string>() + ")").c_str());
  for (const json& e : experiments) {
    std::printf("%s %s: ", e["experiment"].get<std::string>().c_str(), e["point"].get<std::string>().c_str());
    if (e["experiment_id"].is_null()) {
      std::printf("not started\n");
      continue;
    }
    std::printf("experiment %lld, %s, %lld trial(s)", static_cast<long long>(e["experiment_id"].get<std::int64_t>()),
                e["status"].get<std::string>().c_str(), static_cast<long long>(e["trials"].get<std::int64_t>()));
    const json& findings = e["shards"].is_object() ? e["shards"]["findings"] : json(nullptr);
    if (findings.is_object() && findings.contains("accuracy"))
      std::printf(", accuracy %.3f%s", findings["accuracy"].get<double>(),
                  e["shards"]["complete"].get<bool>() ? "" : " (shards so far)");
    std::printf("\n");
  }
  std::string summary;
  for (const auto& [state, n] : report["counts"].items())
    summary += (summary.empty() ? "" : ", ") + std::to_string(n.get<int>()) + " " + state;
  std::printf("%zu task(s): %s\n", total, summary.c_str());
  return 0;
}

int sweep_resubmit(const SweepOptions& o, std::int64_t sweep_id, std::vector<int> wanted) {
  db::Store store(o.db);
  const auto r = find_sweep(store, o, sweep_id, "resubmit");
  if (!r) return 1;
  const SweepSpec spec = stored_spec(*r);
  const std::vector<SweepTask> tasks = sweep_tasks(spec, r->id);
  std::vector<SweepTask> again;
  if (wanted.empty()) {
    const json states = task_states(store, *r, tasks, latest_model_ids(store));
    for (std::size_t k = 0; k < tasks.size(); ++k) {
      const std::string state = states[k]["state"];
      if (state == "failed" || state == "lost" || state == "not run") again.push_back(tasks[k]);
    }
  } else {
    for (int k : wanted) {
      if (k < 0 || k >= int(tasks.size())) {
        std::fprintf(stderr, "aspectlab: sweep resubmit: sweep %lld has tasks 0 to %zu, not %d\n",
                     static_cast<long long>(r->id), tasks.size() - 1, k);
        return 2;
      }
      again.push_back(tasks[std::size_t(k)]);
    }
  }
  if (again.empty()) {
    std::fprintf(stderr, "sweep %lld: no task failed or is missing; nothing to resubmit\n",
                 static_cast<long long>(r->id));
    return 0;
  }
  std::fprintf(stderr, "sweep %lld: again: task(s) %s\n", static_cast<long long>(r->id), task_list(again).c_str());
  if (r->engine == "local") return run_locally(o, r->id, again) ? 0 : 1;
  const fs::path script = fs::absolute(sweep_dir(o, r->id)) / "sweep.sbatch";
  if (!fs::exists(script)) {
    std::fprintf(stderr, "aspectlab: sweep resubmit: %s is gone (give the sweep's --out)\n", script.c_str());
    return 1;
  }
  const auto job = submit(script, task_list(again));
  if (!job) {
    std::fprintf(stderr, "aspectlab: sweep %lld: sbatch refused %s\n", static_cast<long long>(r->id), script.c_str());
    return 1;
  }
  store.add_sweep_job(r->id, *job);
  std::fprintf(stderr, "sweep %lld: resubmitted as Slurm job %s\n", static_cast<long long>(r->id), job->c_str());
  return 0;
}

}  // namespace aspectlab::app
