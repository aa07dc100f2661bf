// aspectlab: the command-line entry point — `serve` runs the lab server, `experiment`
// runs batch experiments. Exit status 0 on success, 2 on bad usage or bad input.
#include <malloc.h>

#include <condition_variable>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <mutex>
#include <sstream>
#include <stop_token>
#include <thread>

#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>
#include <CLI/CLI.hpp>

#include "app/catalog.hpp"
#include "app/experiment_registry.hpp"
#include "app/experiments.hpp"
#include "app/model_commands.hpp"
#include "app/pomdp_commands.hpp"
#include "app/report.hpp"
#include "app/sim_commands.hpp"
#include "app/sweep.hpp"
#include "app/worlds.hpp"
#include "core/model/model_json.hpp"
#include "core/pomdp/pomdp_format.hpp"
#include "db/store.hpp"
#include "server/access_gate.hpp"
#include "server/api.hpp"
#include "server/experiment_command.hpp"
#include "server/net.hpp"
#include "server/problem.hpp"
#include "server/site_policy.hpp"

using namespace aspectlab;
using namespace aspectlab::app;
using namespace aspectlab::server;

namespace {

struct ServeOptions {
  std::string host = "127.0.0.1";
  int port = 8080;
  std::string db = "var/aspectlab.db";
  std::string data = default_data_dir().string();
  std::string web = (default_data_dir().parent_path() / "web" / "dist").string();
  std::string report = (default_data_dir().parent_path() / "docs" / "report").string();
  int workers = 2;
  int threads = 2;
  int handler_threads = 0;
  std::size_t max_connections = 0;
  NetConfig limits;  // the WebSocket client limits, as given
  std::string token;
  std::vector<std::string> allowed_hosts;
};

int serve(const ServeOptions& o) {
  if (const std::filesystem::path db_path(o.db); !db::is_postgres_url(o.db) && db_path.has_parent_path())
    std::filesystem::create_directories(db_path.parent_path());
  db::Store store(o.db);
  if (store.interrupted_at_open())
    spdlog::warn("{} trial(s) were running when the last server stopped; marked FAILED (interrupted)",
                 store.interrupted_at_open());
  const Catalog catalog = Catalog::load(o.data, store);
  ChannelHub hub(lab_channels());
  TaskQueue tasks(
      o.workers, 64, [&hub](const TaskInfo& t) { hub.publish("/task/status", t.to_json()); }, &store);
  Api api({store, catalog, tasks, hub, o.web, o.data, o.report});
  // What the last run left: a task that was running is over (interrupted), one still queued runs.
  const auto queued = store.recover_tasks(
      problem_json(500, "interrupted", "the server stopped while this task ran; start it again to rerun it"));
  if (!queued.empty()) spdlog::info("{} task(s) left queued by the last run are queued again", queued.size());
  tasks.resume(queued, [&api](const TaskInfo& t) { return api.body_for(t); });

  NetConfig cfg = o.limits;
  cfg.host = o.host;
  cfg.port = std::uint16_t(o.port);
  cfg.threads = o.threads;
  cfg.handler_threads = o.handler_threads;
  cfg.max_connections = o.max_connections;
  cfg.allowed_hosts = o.allowed_hosts;
  const SitePolicy policy = SitePolicy::for_bind(o.host, o.allowed_hosts);
  const bool loopback = o.host == "127.0.0.1" || o.host == "localhost" || o.host == "::1";
  cfg.token = o.token;
  if (!loopback && cfg.token.empty()) cfg.token = AccessGate::random_secret();  // never open beyond this machine
  if (!loopback)
    spdlog::warn("bound to {}: reachable from other machines; every request but /healthz must carry the token{}",
                 o.host, o.token.empty() ? " (generated; see the login link below)" : "");
  std::string names;
  for (const std::string& h : policy.hosts()) names += (names.empty() ? "" : ", ") + h;
  spdlog::info("answering to the host names {} (--allow-host adds one)", names);
  NetServer net(cfg, api, hub);
  // A CLI experiment killed while the server runs leaves its trial RUNNING: look for such every
  // two seconds, not only when the store opens.
  std::jthread reaper([&store](std::stop_token stop) {
    std::mutex m;
    std::condition_variable_any cv;
    std::unique_lock lock(m);
    for (;;) {
      cv.wait_for(lock, stop, std::chrono::seconds(2), [] { return false; });
      if (stop.stop_requested()) return;
      if (const int n = store.mark_dead_runners())
        spdlog::warn("{} trial(s) whose runner is gone marked FAILED (interrupted)", n);
      // glibc keeps what was freed in its arenas: hand it back, so memory returns after a
      // crowd of clients (and their queues) leaves.
      malloc_trim(0);
    }
  });
  net.run([&](std::uint16_t port) {
    // This line is what scripts wait for; keep its form.
    std::printf("aspectlab serving on http://%s:%u (db %s, %zu scenario(s))\n", o.host.c_str(), unsigned(port),
                db::printable_location(o.db).c_str(), catalog.scenarios().size());
    if (const std::string code = net.issue_login_code(); !code.empty()) {
      const std::string at = o.host == "0.0.0.0" || o.host == "::" ? "THIS-HOST" : o.host;
      std::printf("open once to log in: http://%s:%u/login?code=%s\n", at.c_str(), unsigned(port), code.c_str());
      if (o.token.empty()) std::printf("access token (Authorization: Bearer): %s\n", cfg.token.c_str());
    }
    std::fflush(stdout);
  });
  spdlog::info("shutting down");
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  spdlog::set_default_logger(spdlog::stderr_color_mt("aspectlab"));  // stdout is for results
  CLI::App app{"aspectlab: a robot lab that learns skills, models objects and plans with them"};
  app.require_subcommand(1);
  app.set_version_flag("--version", git_version());

  ServeOptions so;
  auto* serve_cmd = app.add_subcommand("serve", "run the lab server (dashboard, REST, WebSocket)");
  serve_cmd->add_option("--host", so.host, "address to bind")->capture_default_str();
  serve_cmd->add_option("--port", so.port, "port (0 picks a free one)")
      ->check(CLI::Range(0, 65535))
      ->capture_default_str();
  serve_cmd
      ->add_option("--db", so.db, "the store: an SQLite file or a postgresql:// URL (created or migrated as needed)")
      ->capture_default_str();
  serve_cmd->add_option("--data", so.data, "data directory (models/, scenes/)")->capture_default_str();
  serve_cmd->add_option("--web", so.web, "built web app to serve at /")->capture_default_str();
  serve_cmd->add_option("--report", so.report, "the report (aspectlab report --out) to serve at /report/")
      ->capture_default_str();
  serve_cmd->add_option("--workers", so.workers, "task worker threads")
      ->check(CLI::Range(1, 64))
      ->capture_default_str();
  serve_cmd->add_option("--threads", so.threads, "network threads")->check(CLI::Range(1, 64))->capture_default_str();
  serve_cmd
      ->add_option("--handler-threads", so.handler_threads,
                   "threads for REST handlers (store reads, JSON); 0: one per core")
      ->check(CLI::Range(0, 64))
      ->capture_default_str();
  serve_cmd
      ->add_option("--max-connections", so.max_connections,
                   "open connections at most (0: the descriptor limit less a reserve)")
      ->capture_default_str();
  serve_cmd->add_option("--token", so.token,
                        "require this token of every request but /healthz (bearer header, or the cookie of the "
                        "login link printed at start); generated when --host is not a loopback address");
  serve_cmd
      ->add_option("--ws-queue-frames", so.limits.client_queue_frames,
                   "frames queued for one WebSocket client at most (stale ones are dropped first)")
      ->check(CLI::Range(std::size_t(4), std::size_t(1) << 20))
      ->capture_default_str();
  serve_cmd
      ->add_option("--ws-queue-bytes", so.limits.client_queue_bytes, "bytes queued for one WebSocket client at most")
      ->check(CLI::Range(std::size_t(64) << 10, std::size_t(1) << 30))
      ->capture_default_str();
  serve_cmd
      ->add_option("--ws-slow-client-ms", so.limits.slow_client_timeout_ms,
                   "close a WebSocket client that takes no message this long while its queue overflows")
      ->check(CLI::Range(100, 3'600'000))
      ->capture_default_str();
  serve_cmd
      ->add_option("--ws-message-burst", so.limits.client_message_burst, "messages a WebSocket client may send at once")
      ->check(CLI::Range(1, 1'000'000))
      ->capture_default_str();
  serve_cmd
      ->add_option("--ws-messages-per-second", so.limits.client_messages_per_second,
                   "messages a WebSocket client may send a second, on average; beyond, it is closed")
      ->check(CLI::Range(1, 1'000'000))
      ->capture_default_str();
  serve_cmd->add_option("--allow-host", so.allowed_hosts,
                        "a host name the server also answers to (Host and Origin), beyond the loopback names and "
                        "the bound address; repeatable");

  bool list = false;
  auto* exp_cmd = app.add_subcommand("experiment", "run a batch experiment");
  exp_cmd->add_flag("--list", list, "list the experiments");
  bool openapi = false;
  exp_cmd->add_flag("--openapi-schema", openapi,
                    "print the JSON Schema of a REST experiment request, as server/openapi.json must hold it");
  exp_cmd->require_subcommand(0, 1);
  // One subcommand per registered experiment, its options from the experiment's declaration.
  std::vector<std::unique_ptr<ExperimentCommand>> experiments;
  for (const ExperimentSpec& spec : ExperimentRegistry::instance().all())
    experiments.push_back(std::make_unique<ExperimentCommand>(*exp_cmd, spec));
  const ExperimentResultsCommand results_cmd(*exp_cmd);

  SweepOptions sweep_o;
  sweep_o.data_dir = default_data_dir().string();
  auto* sweep_cmd = app.add_subcommand(
      "sweep", "run a grid of sharded experiments (a sweep file) on this machine or as a Slurm array job");
  sweep_cmd->add_option("file", sweep_o.file, "the sweep file (JSON; see app/sweep.hpp)");
  sweep_cmd->add_option("--engine", sweep_o.engine, "local (worker processes here) or slurm (sbatch --array)")
      ->check(CLI::IsMember({"local", "slurm"}))
      ->capture_default_str();
  sweep_cmd->add_option("--workers", sweep_o.workers, "local: processes at once")
      ->check(CLI::Range(1, 256))
      ->capture_default_str();
  const std::string sweep_db_help =
      "the store every task writes: a postgresql:// URL (or an SQLite file on one machine)";
  const std::string sweep_out_help = "where the Slurm script and the task logs go (OUT/sweep-ID/)";
  sweep_cmd->add_option("--db", sweep_o.db, sweep_db_help);
  sweep_cmd->add_option("--out", sweep_o.out, sweep_out_help)->capture_default_str();
  sweep_cmd->add_option("--data", sweep_o.data_dir, "data directory (models/, scenes/)")->capture_default_str();
  std::int64_t sweep_id = 0;
  auto* sweep_status_cmd = sweep_cmd->add_subcommand("status", "each task's state and each experiment's, merged");
  sweep_status_cmd->add_option("id", sweep_id, "the sweep's id")->required();
  sweep_status_cmd->add_flag("--json", sweep_o.json, "print one JSON object");
  sweep_status_cmd->add_option("--db", sweep_o.db, sweep_db_help);
  std::vector<int> resubmit_tasks;
  auto* sweep_resubmit_cmd =
      sweep_cmd->add_subcommand("resubmit", "run again the tasks given, or every task that failed or never ran");
  sweep_resubmit_cmd->add_option("id", sweep_id, "the sweep's id")->required();
  sweep_resubmit_cmd->add_option("--task", resubmit_tasks, "a task's number (repeatable)");
  sweep_resubmit_cmd->add_option("--db", sweep_o.db, sweep_db_help);
  sweep_resubmit_cmd->add_option("--out", sweep_o.out, sweep_out_help)->capture_default_str();
  sweep_resubmit_cmd->add_option("--workers", sweep_o.workers, "local: processes at once")->check(CLI::Range(1, 256));
  sweep_cmd->require_subcommand(0, 1);

  ExportPomdpOptions eo;
  eo.data_dir = default_data_dir().string();
  auto* export_cmd = app.add_subcommand("export-pomdp", "write a task's POMDP in Cassandra's .pomdp format on stdout");
  export_cmd->add_option("--model", eo.model, "a scenario name or a model file")->capture_default_str();
  export_cmd->add_option("--task", eo.task, "recognize | goal")
      ->check(CLI::IsMember({"recognize", "goal"}))
      ->capture_default_str();
  export_cmd->add_option("--goal", eo.goal, "for --task goal: PROGRAM[=+|-]")->capture_default_str();
  export_cmd->add_option("--data", eo.data_dir, "data directory")->capture_default_str();

  SolveOptions solve_o;
  auto* solve_cmd =
      app.add_subcommand("solve", "solve a .pomdp or .pomdpx file with HSVI2, printing the bounds as it goes");
  solve_cmd->add_option("file", solve_o.file, "the .pomdp or .pomdpx file")->required();
  solve_cmd->add_option("--timeout", solve_o.timeout_s, "a deadline in seconds")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  solve_cmd->add_option("--backups", solve_o.backups, "a work budget: stop after this many backups (reproducible)")
      ->check(CLI::PositiveNumber);
  solve_cmd->add_option("--precision", solve_o.precision, "target gap at the initial belief")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  solve_cmd
      ->add_option("--algorithm", solve_o.algorithm,
                   "hsvi2 (as Smith & Simmons), hsvi2-gap (trials aim at half the open gap), hsvi2-mixed (both share "
                   "the time) or hsvi2-sampled (hsvi2-mixed, each trial's observation drawn in proportion to its "
                   "weighted excess uncertainty)")
      ->check(CLI::IsMember({"hsvi2", "hsvi2-gap", "hsvi2-mixed", "hsvi2-sampled"}))
      ->capture_default_str();
  solve_cmd->add_flag("--closed-policy", solve_o.closed_policy,
                      "keep every vector a kept one was built from, so acting by the policy earns its lower bound "
                      "before convergence too (slower)");
  solve_cmd
      ->add_option("--merge-observations", solve_o.merged_observation_mass,
                   "at each belief, take the least likely observations of each action, together at most this share "
                   "of their probability, as one (bounded by one vector below and by the corners above: both stay "
                   "bounds; for models whose readings are all a little noisy)")
      ->check(CLI::Range(0.0, 0.5))
      ->capture_default_str();
  solve_cmd->add_option("--policy-out", solve_o.policy_out, "write the policy (.json, or APPL XML for .policy/.xml)");
  solve_cmd
      ->add_option("--simulate", solve_o.simulate_runs,
                   "then act by the policy this many times (seed 1) and report the mean discounted reward")
      ->check(CLI::NonNegativeNumber);
  solve_cmd->add_option("--memory-mb", solve_o.memory_mb, "memory budget of the two bounds, in MB")
      ->check(CLI::Range(16.0, 1e6))
      ->capture_default_str();
  solve_cmd
      ->add_option("--threads", solve_o.threads,
                   "threads sharing the work at each belief node (a --backups budget gives the same solve on every "
                   "run for a given count; 1 is what the benchmark tables compare with one-core solvers)")
      ->check(CLI::Range(1, 64))
      ->capture_default_str();
  solve_cmd->add_flag("--blocks", solve_o.blocks,
                      "back alpha vectors up over the model's blocks of states that share their fully observed "
                      "part (POMDPX fullyObs variables, or the blocks a flat file is found to keep known: mixed "
                      "observability) instead of over every state");
  solve_cmd
      ->add_option("--block-size", solve_o.block_size,
                   "with --blocks: blocks of this many consecutive states (a divisor of the states), for a "
                   "flat file whose states come so")
      ->check(CLI::PositiveNumber);
  solve_cmd->add_flag("--json", solve_o.json, "print one JSON object at the end");

  SimulateOptions sim_o;
  auto* sim_cmd = app.add_subcommand("simulate", "evaluate a policy on a .pomdp file by simulation");
  sim_cmd->add_option("file", sim_o.file, "the .pomdp or .pomdpx file")->required();
  sim_cmd->add_option("--policy", sim_o.policy, "policy file (.json or APPL XML)")->required();
  sim_cmd->add_option("--runs", sim_o.runs, "number of runs")->check(CLI::Range(1, 100000000))->capture_default_str();
  sim_cmd->add_option("--seed", sim_o.seed, "seed")->capture_default_str();
  sim_cmd->add_flag("--json", sim_o.json, "print one JSON object");

  SimRunOptions run_o;
  run_o.data_dir = default_data_dir().string();
  std::string action_list;
  auto* simworld_cmd = app.add_subcommand("sim", "the simulated world");
  simworld_cmd->require_subcommand(1);
  auto* run_cmd = simworld_cmd->add_subcommand("run", "run skills in the simulated world and report what it shows");
  run_cmd->add_option("--scene", run_o.scene, "a scene name under data/scenes or a scene file")->capture_default_str();
  run_cmd->add_option("--object", run_o.object, "the object presented (default: drawn from the seed)");
  run_cmd->add_option("--seed", run_o.seed, "seed of the placement and the physics")->capture_default_str();
  run_cmd->add_option("--actions", action_list, "skills to run, comma separated (e.g. PULL,ROTATE-X)");
  run_cmd->add_option("--model", run_o.model, "model file naming the programs (default: the scene's)");
  run_cmd->add_option("--out", run_o.out, "write every camera frame here as PNG, detections drawn");
  run_cmd->add_option("--data", run_o.data_dir, "data directory")->capture_default_str();
  run_cmd->add_option("--skills", run_o.skills,
                      "what skills learned (REACHGRASP's schemas): read the latest version of this name from --db "
                      "before, store a new one after");
  run_cmd->add_option("--db", run_o.db, "the store that keeps --skills: an SQLite file or a postgresql:// URL");
  run_cmd->add_flag("--json", run_o.json, "print one JSON object");

  // `aspectlab learn` is the registered experiment "learn" under its own, shorter name.
  const ExperimentCommand learn_cmd(app, *ExperimentRegistry::instance().find("learn"));

  ModelShowOptions mo;
  mo.data_dir = default_data_dir().string();
  auto* model_cmd = app.add_subcommand("model", "object models: show one, export its Aspect Transition Graph");
  model_cmd->require_subcommand(1);
  auto* show_cmd = model_cmd->add_subcommand("show", "print a model's programs, aspects and transitions");
  auto* atg_cmd = model_cmd->add_subcommand("atg", "write an object's Aspect Transition Graph (DOT or JSON) on stdout");
  for (auto* c : {show_cmd, atg_cmd}) {
    c->add_option("model", mo.model, "a model file, a name under data/models, or a stored model id (with --db)")
        ->required();
    c->add_option("--db", mo.db, "the store to read a model id from");
    c->add_option("--data", mo.data_dir, "data directory")->capture_default_str();
  }
  atg_cmd->add_option("--object", mo.object, "the object (default: the model's first)");
  atg_cmd->add_option("--format", mo.format, "dot | json")
      ->check(CLI::IsMember({"dot", "json"}))
      ->capture_default_str();
  atg_cmd->add_option("--min-p", mo.min_probability, "drop edges less likely than this")
      ->check(CLI::Range(0.0, 1.0))
      ->capture_default_str();

  ReportOptions ro;
  ro.data_dir = default_data_dir().string();
  auto* report_cmd = app.add_subcommand(
      "report", "run every experiment behind a figure or table of the dissertation and write one Markdown page");
  report_cmd->add_option("--out", ro.out, "the folder to write index.md, results.json and the plots into")->required();
  report_cmd->add_flag("--quick", ro.quick, "a few trials per section: a check in minutes, not the numbers");
  report_cmd->add_option("--data", ro.data_dir, "data directory")->capture_default_str();

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) { return app.exit(e); } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::fprintf(stderr, "aspectlab: %s (see --help)\n", e.what());
    return 2;
  }

  try {
    if (serve_cmd->parsed()) return serve(so);
    if (solve_cmd->parsed()) return run_solve(solve_o);
    if (export_cmd->parsed()) return run_export_pomdp(eo);
    if (sim_cmd->parsed()) return run_simulate(sim_o);
    if (learn_cmd.parsed()) return learn_cmd.run();
    if (show_cmd->parsed()) return run_model_show(mo);
    if (report_cmd->parsed()) {
      ro.progress = [](const std::string& line) { std::fprintf(stderr, "%s\n", line.c_str()); };
      const nlohmann::json r = write_report(ro);
      std::printf("wrote %s (%.0f s)\n", (ro.out / "index.md").c_str(), r["seconds"].get<double>());
      return 0;
    }
    if (atg_cmd->parsed()) return run_model_atg(mo);
    if (run_cmd->parsed()) {
      std::stringstream list_in(action_list);
      for (std::string a; std::getline(list_in, a, ',');)
        if (!a.empty()) run_o.actions.push_back(a);
      return run_sim(run_o);
    }
    if (sweep_cmd->parsed()) {
      if (sweep_o.db.empty()) {
        std::fprintf(stderr, "aspectlab: sweep: --db is required: the store every task writes\n");
        return 2;
      }
      if (sweep_status_cmd->parsed()) return sweep_status(sweep_o, sweep_id);
      if (sweep_resubmit_cmd->parsed()) return sweep_resubmit(sweep_o, sweep_id, resubmit_tasks);
      if (sweep_o.file.empty()) {
        std::fprintf(stderr, "aspectlab: sweep: give a sweep file, or status ID, or resubmit ID\n");
        return 2;
      }
      return run_sweep(sweep_o);
    }
    if (exp_cmd->parsed()) {
      if (openapi) {
        std::printf("%s\n", ExperimentRegistry::instance().openapi_request_schema().dump(2).c_str());
        return 0;
      }
      for (const auto& e : experiments)
        if (e->parsed()) return e->run();
      if (results_cmd.parsed()) return results_cmd.run();
      for (const ExperimentSpec& e : ExperimentRegistry::instance().all())
        std::printf("%-18s %s\n", e.name.c_str(), e.description.c_str());
      return list ? 0 : 2;
    }
  } catch (const ParameterError& e) {
    std::fprintf(stderr, "aspectlab: %s\n", e.what());
    return 2;
  } catch (const pomdp::FormatError& e) {
    std::fprintf(stderr, "aspectlab: %s\n", e.what());
    return 2;
  } catch (const ModelError& e) {
    std::fprintf(stderr, "aspectlab: %s\n", e.what());
    return 2;
  } catch (const sim::SceneError& e) {
    std::fprintf(stderr, "aspectlab: %s\n", e.what());
    return 2;
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "aspectlab: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "aspectlab: %s\n", e.what());
    return 1;
  }
  return 2;
}
