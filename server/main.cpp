// aspectlab: the command-line entry point — `serve` runs the lab server, `experiment`
// runs batch experiments. Exit status 0 on success, 2 on bad usage or bad input.
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <sstream>

#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>
#include <CLI/CLI.hpp>

#include "core/model/model_json.hpp"
#include "core/pomdp/pomdp_format.hpp"
#include "db/store.hpp"
#include "server/api.hpp"
#include "server/catalog.hpp"
#include "server/experiments.hpp"
#include "server/learn_command.hpp"
#include "server/model_commands.hpp"
#include "server/net.hpp"
#include "server/pomdp_commands.hpp"
#include "server/sim_commands.hpp"
#include "server/visual_recognition.hpp"
#include "server/worlds.hpp"

using namespace aspectlab;
using namespace aspectlab::server;

namespace {

struct ServeOptions {
  std::string host = "127.0.0.1";
  int port = 8080;
  std::string db = "var/aspectlab.db";
  std::string data = default_data_dir().string();
  std::string web = (default_data_dir().parent_path() / "web" / "dist").string();
  int workers = 2;
  int threads = 2;
};

int serve(const ServeOptions& o) {
  const std::filesystem::path db_path(o.db);
  if (db_path.has_parent_path()) std::filesystem::create_directories(db_path.parent_path());
  db::Store store(db_path);
  if (store.interrupted_at_open())
    spdlog::warn("{} trial(s) were running when the last server stopped; marked FAILED (interrupted)",
                 store.interrupted_at_open());
  const Catalog catalog = Catalog::load(o.data, store);
  ChannelHub hub(lab_channels());
  TaskQueue tasks(o.workers, 64, [&hub](const TaskInfo& t) { hub.publish("/task/status", t.to_json()); });
  Api api({store, catalog, tasks, hub, o.web, o.data});

  NetConfig cfg;
  cfg.host = o.host;
  cfg.port = std::uint16_t(o.port);
  cfg.threads = o.threads;
  NetServer net(cfg, api, hub);
  net.run([&](std::uint16_t port) {
    // This line is what scripts wait for; keep its form.
    std::printf("aspectlab serving on http://%s:%u (db %s, %zu scenario(s))\n", o.host.c_str(), unsigned(port),
                o.db.c_str(), catalog.scenarios().size());
    std::fflush(stdout);
  });
  spdlog::info("shutting down");
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  spdlog::set_default_logger(spdlog::stderr_color_mt("aspectlab"));  // stdout is for results
  constexpr const char* kModelHelp =
      "the object model: a file, a name under data/models, or a stored model id (with --db)";
  CLI::App app{"aspectlab: a robot lab that learns skills, models objects and plans with them"};
  app.require_subcommand(1);
  app.set_version_flag("--version", git_version());

  ServeOptions so;
  auto* serve_cmd = app.add_subcommand("serve", "run the lab server (dashboard, REST, WebSocket)");
  serve_cmd->add_option("--host", so.host, "address to bind")->capture_default_str();
  serve_cmd->add_option("--port", so.port, "port (0 picks a free one)")
      ->check(CLI::Range(0, 65535))
      ->capture_default_str();
  serve_cmd->add_option("--db", so.db, "SQLite store (created and migrated if needed)")->capture_default_str();
  serve_cmd->add_option("--data", so.data, "data directory (models/, scenes/)")->capture_default_str();
  serve_cmd->add_option("--web", so.web, "built web app to serve at /")->capture_default_str();
  serve_cmd->add_option("--workers", so.workers, "task worker threads")
      ->check(CLI::Range(1, 64))
      ->capture_default_str();
  serve_cmd->add_option("--threads", so.threads, "network threads")->check(CLI::Range(1, 64))->capture_default_str();

  BoxRecognitionOptions bo;
  bo.data_dir = default_data_dir().string();
  bool list = false;
  auto* exp_cmd = app.add_subcommand("experiment", "run a batch experiment");
  exp_cmd->add_flag("--list", list, "list the experiments");
  exp_cmd->require_subcommand(0, 1);
  auto* box = exp_cmd->add_subcommand("box-recognition", "two-box recognition on the model or sim world (Sec. 4.4.1)");
  std::string planner_help = "planner:";
  for (const auto& p : planner_names()) planner_help += " " + p.name;
  box->add_option("--planner", bo.planner, planner_help)->capture_default_str();
  box->add_option("--filter", bo.filter, "belief filter: bayes (exact) | particles")->capture_default_str();
  box->add_option("--trials", bo.trials, "number of trials")->check(CLI::Range(1, 1000000))->capture_default_str();
  box->add_option("--seed", bo.seed, "root seed; trial i uses a seed derived from it")->capture_default_str();
  box->add_option("--max-actions", bo.max_actions, "action budget per trial")
      ->check(CLI::Range(1, 1000))
      ->capture_default_str();
  box->add_option("--threshold", bo.threshold, "stop when max P(object) reaches this")
      ->check(CLI::Range(0.5, 1.0))
      ->capture_default_str();
  box->add_option("--db", bo.db, "store the experiment and its trials in this SQLite file");
  box->add_option("--model", bo.model, kModelHelp)->capture_default_str();
  box->add_option("--data", bo.data_dir, "data directory")->capture_default_str();
  box->add_option("--world", bo.world, "model (sample the object model) | sim (physics, robot, camera)")
      ->check(CLI::IsMember(world_names()))
      ->capture_default_str();
  box->add_option("--scene", bo.scene, "the sim world's scene: a name under data/scenes or a file")
      ->capture_default_str();
  box->add_flag("--json", bo.json, "print one JSON object instead of a table");

  BoxGoalOptions go;
  go.data_dir = default_data_dir().string();
  auto* goal_cmd = exp_cmd->add_subcommand("box-goal", "goal task on the model world (Sec. 5.2.1)");
  goal_cmd->add_option("--goal", go.goal, "goal program state: PROGRAM[=+|-], tagK for TRACK-tagK")
      ->capture_default_str();
  goal_cmd->add_option("--planner", go.planner, planner_help)->capture_default_str();
  goal_cmd->add_option("--object", go.object, "object presented")->capture_default_str();
  goal_cmd->add_option("--trials", go.trials, "number of trials")->check(CLI::Range(1, 1000000))->capture_default_str();
  goal_cmd->add_option("--seed", go.seed, "root seed")->capture_default_str();
  goal_cmd->add_option("--max-actions", go.max_actions, "action budget per trial")
      ->check(CLI::Range(1, 1000))
      ->capture_default_str();
  goal_cmd->add_option("--db", go.db,
                       "store the experiment and its trials (and the solved policy) in this SQLite file");
  goal_cmd->add_option("--model", go.model, kModelHelp)->capture_default_str();
  goal_cmd->add_option("--data", go.data_dir, "data directory")->capture_default_str();
  goal_cmd->add_option("--world", go.world, "model | sim")->check(CLI::IsMember(world_names()))->capture_default_str();
  goal_cmd->add_option("--scene", go.scene, "the sim world's scene")->capture_default_str();
  goal_cmd->add_flag("--json", go.json, "print one JSON object");

  MalletLiftOptions lo;
  lo.data_dir = default_data_dir().string();
  auto* lift_cmd =
      exp_cmd->add_subcommand("mallet-lift", "Dexter lifts the mallet, planning on its ATG (Figs. 3.4-3.5)");
  lift_cmd->add_option("--seed", lo.seed, "root seed")->capture_default_str();
  lift_cmd->add_option("--model", lo.model, std::string(kModelHelp) + "; it needs a LIFT program")
      ->capture_default_str();
  lift_cmd->add_option("--scene", lo.scene, "the sim world's scene")->capture_default_str();
  lift_cmd->add_option("--filter", lo.filter, "belief filter: bayes | particles")->capture_default_str();
  lift_cmd->add_option("--db", lo.db, "store the experiment and its trials in this SQLite file");
  lift_cmd->add_option("--data", lo.data_dir, "data directory")->capture_default_str();
  lift_cmd->add_flag("--json", lo.json, "print one JSON object");

  SearchTrackOptions_ sto;
  sto.data_dir = default_data_dir().string();
  auto* st_cmd = exp_cmd->add_subcommand("searchtrack", "learn the SEARCHTRACK schema on the pan/tilt head (Fig. 2.1)");
  st_cmd->add_option("--trials", sto.trials, "learning trials behind the reported policy")
      ->check(CLI::Range(1, 10000))
      ->capture_default_str();
  st_cmd->add_option("--presentations", sto.presentations, "presentations behind the reported search distribution")
      ->check(CLI::Range(1, 10000))
      ->capture_default_str();
  st_cmd->add_option("--seed", sto.seed, "root seed")->capture_default_str();
  st_cmd->add_option("--scene", sto.scene, "a scene with a pan/tilt head and motion_cues")->capture_default_str();
  st_cmd->add_option("--db", sto.db, "store the experiment and each presentation as a trial in this SQLite file");
  st_cmd->add_option("--data", sto.data_dir, "data directory")->capture_default_str();
  st_cmd->add_flag("--json", sto.json, "print one JSON object");

  VisualRecognitionOptions vro;
  vro.data_dir = default_data_dir().string();
  auto* vr_cmd = exp_cmd->add_subcommand(
      "visual-recognition", "four objects recognised by looking only, and with manual actions allowed (Table 3.1)");
  vr_cmd->add_option("--trials", vro.trials, "presentations per condition (balanced over the objects)")
      ->check(CLI::Range(1, 100000))
      ->capture_default_str();
  vr_cmd->add_option("--seed", vro.seed, "root seed")->capture_default_str();
  vr_cmd->add_option("--model", vro.model, kModelHelp)->capture_default_str();
  vr_cmd->add_option("--scene", vro.scene, "the sim world's scene")->capture_default_str();
  vr_cmd->add_option("--visual-actions", vro.visual_actions, "action budget with visual programs only")
      ->check(CLI::Range(0, 100))
      ->capture_default_str();
  vr_cmd->add_option("--manual-actions", vro.manual_actions, "action budget with manual programs allowed")
      ->check(CLI::Range(0, 100))
      ->capture_default_str();
  vr_cmd->add_option("--filter", vro.filter, "belief filter: bayes | particles")->capture_default_str();
  vr_cmd->add_option("--db", vro.db, "store the experiment and its trials in this SQLite file");
  vr_cmd->add_option("--data", vro.data_dir, "data directory")->capture_default_str();
  vr_cmd->add_flag("--json", vro.json, "print one JSON object");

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
  auto* solve_cmd = app.add_subcommand("solve", "solve a .pomdp file with HSVI2, printing the bounds as it goes");
  solve_cmd->add_option("file", solve_o.file, "the .pomdp file")->required();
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
                   "hsvi2 (as Smith & Simmons), hsvi2-gap (trials aim at half the open gap) or hsvi2-mixed (both share "
                   "the time)")
      ->check(CLI::IsMember({"hsvi2", "hsvi2-gap", "hsvi2-mixed"}))
      ->capture_default_str();
  solve_cmd->add_flag("--closed-policy", solve_o.closed_policy,
                      "keep every vector a kept one was built from, so acting by the policy earns its lower bound "
                      "before convergence too (slower)");
  solve_cmd->add_option("--policy-out", solve_o.policy_out, "write the policy (.json, or APPL XML for .policy/.xml)");
  solve_cmd->add_flag("--json", solve_o.json, "print one JSON object at the end");

  SimulateOptions sim_o;
  auto* sim_cmd = app.add_subcommand("simulate", "evaluate a policy on a .pomdp file by simulation");
  sim_cmd->add_option("file", sim_o.file, "the .pomdp file")->required();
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
  run_cmd->add_flag("--json", run_o.json, "print one JSON object");

  LearnOptions learn_o;
  learn_o.data_dir = default_data_dir().string();
  auto* learn_cmd =
      app.add_subcommand("learn", "explore in the sim world and learn an object model from what was seen");
  learn_cmd->add_option("--scene", learn_o.scene, "the scene (its model file names the programs and objects)")
      ->capture_default_str();
  learn_cmd->add_option("--episodes", learn_o.episodes, "presentations")
      ->check(CLI::Range(1, 100000))
      ->capture_default_str();
  learn_cmd->add_option("--steps", learn_o.steps, "skills per episode")
      ->check(CLI::Range(1, 100))
      ->capture_default_str();
  learn_cmd->add_option("--seed", learn_o.seed, "root seed")->capture_default_str();
  learn_cmd->add_option("--name", learn_o.name, "the learned model's name (default: SCENE-learned)");
  learn_cmd->add_option("--out", learn_o.out, "write the learned model file here");
  learn_cmd->add_option("--db", learn_o.db, "store it as a new model version");
  learn_cmd->add_option("--data", learn_o.data_dir, "data directory")->capture_default_str();
  learn_cmd->add_flag("--json", learn_o.json, "print one JSON object");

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
    if (learn_cmd->parsed()) return run_learn(learn_o);
    if (show_cmd->parsed()) return run_model_show(mo);
    if (atg_cmd->parsed()) return run_model_atg(mo);
    if (run_cmd->parsed()) {
      std::stringstream list_in(action_list);
      for (std::string a; std::getline(list_in, a, ',');)
        if (!a.empty()) run_o.actions.push_back(a);
      return run_sim(run_o);
    }
    if (exp_cmd->parsed()) {
      if (goal_cmd->parsed()) return run_box_goal(go);
      if (lift_cmd->parsed()) return run_mallet_lift(lo);
      if (st_cmd->parsed()) return run_searchtrack(sto);
      if (vr_cmd->parsed()) return run_visual_recognition(vro);
      if (list || !box->parsed()) {
        for (const auto& e : experiment_names()) std::printf("%-18s %s\n", e.name.c_str(), e.description.c_str());
        return list ? 0 : 2;
      }
      if (!is_planner(bo.planner)) {
        std::string known;
        for (const auto& p : planner_names()) known += " " + p.name;
        std::fprintf(stderr, "aspectlab: unknown planner '%s' (known:%s)\n", bo.planner.c_str(), known.c_str());
        return 2;
      }
      return run_box_recognition(bo);
    }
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
