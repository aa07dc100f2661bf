#include "server/experiments.hpp"

#include <cstdio>
#include <iostream>
#include <memory>

#include "core/experiment/recognition_experiment.hpp"
#include "core/model/atg.hpp"
#include "core/model/model_json.hpp"
#include "core/plan/object_pomdp.hpp"
#include "core/plan/pomdp_planner.hpp"
#include "core/pomdp/pomdp_format.hpp"
#include "core/skills/searchtrack.hpp"
#include "core/plan/atg_planner.hpp"
#include "db/trial_recorder.hpp"
#include "server/catalog.hpp"
#include "server/model_source.hpp"
#include "server/policy_cache.hpp"
#include "server/worlds.hpp"
#include "sim/searchtrack_world.hpp"
#include "sim/sim_world.hpp"

namespace aspectlab::server {

using nlohmann::json;

const std::vector<NamedEntry>& experiment_names() {
  static const std::vector<NamedEntry> names = {
      {"box-recognition",
       "uBot two-box recognition (Sec. 4.4.1, 5.2.2) on the model or sim world: accuracy, mean actions, confusion "
       "matrix"},
      {"box-goal", "uBot goal task (Sec. 5.2.1): act until a goal program state (e.g. tag 4 seen) holds; success rate"},
      {"searchtrack",
       "the SEARCHTRACK schema learned on Dexter's pan/tilt head: policy, learning curve, search distribution (Fig. "
       "2.1)"},
      {"mallet-lift",
       "Dexter lifts the mallet from both presentations by planning on its ATG in the sim world (Figs. 3.4-3.5)"},
      {"visual-recognition",
       "Dexter recognises four objects with a learned model, by looking only and with manual actions allowed (Table "
       "3.1)"},
  };
  return names;
}

db::NewTrial batch_trial(std::optional<std::int64_t> experiment_id, std::optional<std::int64_t> model_id,
                         const std::string& scenario, const std::string& planner, const json& parameters,
                         std::uint64_t seed) {
  db::NewTrial t;
  t.experiment_id = experiment_id;
  t.model_id = model_id;
  t.scenario = scenario;
  t.planner = planner;
  t.parameters = parameters;
  t.root_seed = seed;
  t.git_version = git_version();
  t.host = host_name();
  return t;
}

std::unique_ptr<db::Store> open_store(const std::optional<std::string>& file) {
  return file ? std::make_unique<db::Store>(*file) : nullptr;
}

void finish_experiment(db::Store* store, std::optional<std::int64_t> experiment_id, json& out) {
  if (!store || !experiment_id) return;
  out["experiment_id"] = *experiment_id;
  store->finish_experiment(*experiment_id, db::RunStatus::Succeeded, out);
}

RecordedTrials::RecordedTrials(db::Store* store, const ObjectModel& model,
                               std::function<db::NewTrial(std::uint64_t)> row,
                               std::function<void(int, const RecognitionSummary&)> after)
    : store_(store), model_(model), row_(std::move(row)), after_(std::move(after)) {
  running_.confusion.assign(model.num_objects(), std::vector<int>(model.num_objects(), 0));
}

TrialHooks RecordedTrials::hooks() {
  TrialHooks h;
  h.begin = [this](int, std::uint64_t seed) -> EventSink& {
    actions_.actions.clear();
    if (!store_) return actions_;
    recorder_ = std::make_unique<db::TrialRecorder>(*store_, model_, row_(seed));
    sinks_ = std::make_unique<FanoutSink>(std::vector<EventSink*>{recorder_.get(), &actions_});
    return *sinks_;
  };
  h.end = [this](int i, const EpisodeResult& r) {
    if (recorder_) recorder_->finish(r);
    recorder_.reset();
    running_.add(r);
    if (after_) after_(i, running_);
  };
  return h;
}

int run_box_recognition(const BoxRecognitionOptions& o) {
  const std::unique_ptr<db::Store> store = open_store(o.db);
  const ResolvedModel resolved = resolve_model(o.model, o.data_dir, store.get());
  const auto& model = resolved.model;
  const auto model_id = resolved.id;
  if (!is_planner(o.planner)) throw std::invalid_argument("unknown planner '" + o.planner + "'");

  const json parameters = {
      {"planner", o.planner},         {"filter", o.filter},       {"trials", o.trials}, {"seed", o.seed},
      {"max_actions", o.max_actions}, {"threshold", o.threshold}, {"world", o.world},   {"model", o.model}};
  std::optional<std::int64_t> experiment_id;
  if (store) experiment_id = store->begin_experiment("box-recognition", parameters);

  const int every = std::max(1, o.trials / 10);
  RecordedTrials recorded(
      store.get(), *model,
      [&](std::uint64_t seed) {
        return batch_trial(experiment_id, model_id, model->name, o.planner, parameters, seed);
      },
      [&](int i, const RecognitionSummary& so_far) {
        if ((i + 1) % every == 0 || i + 1 == o.trials)
          std::fprintf(stderr, "box-recognition: trial %d/%d  accuracy %.3f  mean actions %.2f\n", i + 1, o.trials,
                       so_far.accuracy(), so_far.mean_actions());
      });
  const TrialHooks hooks = recorded.hooks();

  EpisodeConfig config;
  config.max_actions = o.max_actions;
  config.recognition_threshold = o.threshold;
  const auto world = make_world(o.world, *model, o.data_dir, o.scene);
  RecognitionSummary s =
      run_recognition_experiment(*model, *world, o.planner, o.filter, o.trials, o.seed, config, hooks);
  json out = s.to_json(*model);
  out["planner"] = o.planner;
  out["seed"] = o.seed;
  out["world"] = o.world;
  finish_experiment(store.get(), experiment_id, out);

  if (o.json) {
    std::cout << out.dump() << '\n';
  } else {
    std::cout << "box-recognition  planner " << o.planner << "  trials " << s.trials << "  seed " << o.seed << '\n'
              << "accuracy      " << s.accuracy() << '\n'
              << "mean actions  " << s.mean_actions() << '\n'
              << "confusion (rows: truth, columns: recognized)\n";
    std::printf("%-8s", "");
    for (const auto& c : model->objects) std::printf("%8s", c.name.c_str());
    std::printf("\n");
    for (std::size_t t = 0; t < model->num_objects(); ++t) {
      std::printf("%-8s", model->objects[t].name.c_str());
      for (std::size_t r = 0; r < model->num_objects(); ++r) std::printf("%8d", s.confusion[t][r]);
      std::printf("\n");
    }
    std::fflush(stdout);
  }
  return 0;
}

namespace {

GoalSpec parse_goal(const ObjectModel& m, std::string goal) {
  GoalSpec g;
  if (auto eq = goal.find('='); eq != std::string::npos) {
    const std::string v = goal.substr(eq + 1);
    if (v != "+" && v != "-")
      throw std::invalid_argument("--goal: expected PROGRAM, PROGRAM=+ or PROGRAM=-, got '" + goal + "'");
    g.gamma = v == "+" ? Gamma::Plus : Gamma::Minus;
    goal = goal.substr(0, eq);
  }
  auto p = m.find_program(goal);
  if (!p) p = m.find_program("TRACK-" + goal);
  if (!p)
    throw std::invalid_argument("--goal: model '" + m.name + "' has no program '" + goal + "' (nor TRACK-" + goal +
                                ")");
  g.program = *p;
  return g;
}

}  // namespace

int run_box_goal(const BoxGoalOptions& o) {
  const std::unique_ptr<db::Store> store = open_store(o.db);
  const ResolvedModel resolved = resolve_model(o.model, o.data_dir, store.get());
  const auto& model = resolved.model;
  const auto model_id = resolved.id;
  const GoalSpec goal = parse_goal(*model, o.goal);
  const auto object = model->find_object(o.object);
  if (!object) throw std::invalid_argument("--object: model '" + model->name + "' has no object '" + o.object + "'");

  std::unique_ptr<Planner> planner;
  if (o.planner == "pomdp") {
    auto task = std::make_shared<const ObjectPomdp>(ObjectPomdp::goal(*model, goal));
    auto policy = store ? stored_policies(*store, *model_id)(*model, *task) : solve_policy(*task);
    planner = std::make_unique<PomdpPlanner>(std::move(task), std::move(policy));
  } else {
    if (!is_planner(o.planner)) throw std::invalid_argument("unknown planner '" + o.planner + "'");
    planner = make_planner(o.planner, *model);
  }
  auto filter = make_filter("bayes", *model);
  const auto world_ptr = make_world(o.world, *model, o.data_dir, o.scene);
  World& world = *world_ptr;
  EpisodeConfig config;
  config.max_actions = o.max_actions;
  config.goal = Reading{goal.program, goal.gamma};
  const json parameters = {{"goal", o.goal}, {"planner", o.planner},         {"object", o.object}, {"trials", o.trials},
                           {"seed", o.seed}, {"max_actions", o.max_actions}, {"world", o.world},   {"model", o.model}};
  std::optional<std::int64_t> experiment_id;
  if (store) experiment_id = store->begin_experiment("box-goal", parameters);
  int reached = 0;
  long steps_when_reached = 0;
  const int every = std::max(1, o.trials / 10);
  RecordedTrials recorded(
      store.get(), *model,
      [&](std::uint64_t seed) {
        return batch_trial(experiment_id, model_id, model->name, o.planner, parameters, seed);
      },
      [&](int i, const RecognitionSummary&) {
        if ((i + 1) % every == 0 || i + 1 == o.trials)
          std::fprintf(stderr, "box-goal: trial %d/%d  success %.3f\n", i + 1, o.trials, double(reached) / (i + 1));
      });
  TrialHooks hooks = recorded.hooks();
  hooks.present = [&](int) { return Presentation{.object = object}; };
  const auto record = hooks.end;
  hooks.end = [&](int i, const EpisodeResult& r) {
    if (r.goal_true) {  // observed, and really there: a false detection is not a success
      ++reached;
      steps_when_reached += r.actions;
    }
    record(i, r);
  };
  run_trials(world, *planner, *filter, o.trials, o.seed, config, hooks);
  json out = {{"trials", o.trials},
              {"success_rate", double(reached) / o.trials},
              {"mean_steps", reached ? double(steps_when_reached) / reached : 0.0},
              {"goal", model->programs[goal.program].name + "=" + std::string(1, to_char(goal.gamma))},
              {"object", o.object},
              {"planner", o.planner},
              {"world", o.world},
              {"seed", o.seed}};
  finish_experiment(store.get(), experiment_id, out);
  if (o.json)
    std::cout << out.dump() << '\n';
  else
    std::printf(
        "box-goal  planner %s  goal %s  object %s  trials %d\nsuccess rate  %.3f\nmean steps    %.2f (successful "
        "trials)\n",
        o.planner.c_str(), out["goal"].get<std::string>().c_str(), o.object.c_str(), o.trials,
        out["success_rate"].get<double>(), out["mean_steps"].get<double>());
  return 0;
}

json mallet_lift_experiment(const MalletLiftOptions& o, db::Store* store,
                            const std::function<void(const json&)>& progress) {
  const ResolvedModel resolved = resolve_model(o.model, o.data_dir, store);
  const auto& model = resolved.model;
  const auto lift = model->find_program("LIFT");
  if (!lift) throw std::invalid_argument("--model: '" + model->name + "' has no LIFT program");
  AtgPlanner planner(*model, *lift);
  sim::SimOptions sim_options;
  sim_options.stop = o.stop;
  sim::SimWorld world(sim::load_scene(scene_file(o.data_dir, o.scene)), *model, sim_options);
  auto filter = make_filter(o.filter, *model);
  if (!filter) throw std::invalid_argument("unknown filter '" + o.filter + "'");
  const auto model_id = resolved.id;
  std::optional<std::int64_t> experiment_id;
  const json parameters = {
      {"seed", o.seed}, {"model", o.model}, {"scene", o.scene}, {"filter", o.filter}, {"world", "sim"}};
  if (store) experiment_id = store->begin_experiment("mallet-lift", parameters);
  // Figs. 3.4 and 3.5: the mallet in reach, then with its handle out of reach.
  const std::vector<std::pair<std::string, Presentation>> presentations{
      {"in-reach", {.object = 0, .region = "in-reach", .orientation = 0}},
      {"handle-out-of-reach", {.object = 0, .region = "handle-out-of-reach", .orientation = 1}}};
  json runs = json::array();
  RecordedTrials recorded(store, *model, [&](std::uint64_t seed) {
    json trial_parameters = parameters;
    trial_parameters["presentation"] = presentations[runs.size()].first;
    return batch_trial(experiment_id, model_id, model->name, "atg", trial_parameters, seed);
  });
  TrialHooks hooks = recorded.hooks();
  hooks.present = [&](int i) { return presentations[std::size_t(i)].second; };
  const auto record = hooks.end;
  hooks.end = [&](int i, const EpisodeResult& r) {
    json plan = json::array();
    for (const std::size_t a : recorded.actions()) plan.push_back(model->programs[a].name);
    // Lifted: LIFT read '+' and the world agrees (the skill converged with the mallet off the table).
    const bool lifted = r.goal_reached && world.last_skill().name == "LIFT" &&
                        world.last_skill().state == control::ControllerState::Converged;
    runs.push_back({{"presentation", presentations[std::size_t(i)].first},
                    {"plan", plan},
                    {"lifted", lifted},
                    {"replans", planner.replans()},
                    {"believed_aspects", planner.believed()},
                    {"seed", trial_seed(o.seed, std::uint64_t(i))},
                    {"stop", to_string(r.reason)},
                    {"last_skill", world.last_skill().reason}});
    EpisodeResult scored = r;
    scored.goal_true = lifted;
    record(i, scored);
    if (progress) progress(runs.back());
  };
  EpisodeConfig config;
  config.max_actions = 12;
  config.goal = Reading{*lift, Gamma::Plus};
  config.stop = o.stop;
  run_trials(world, planner, *filter, int(presentations.size()), o.seed, config, hooks);
  json out = {{"experiment", "mallet-lift"}, {"seed", o.seed}, {"runs", runs}};
  finish_experiment(store, experiment_id, out);
  return out;
}

int run_mallet_lift(const MalletLiftOptions& o) {
  const std::unique_ptr<db::Store> store = open_store(o.db);
  const json out = mallet_lift_experiment(o, store.get(), [](const json& run) {
    std::fprintf(stderr, "mallet-lift: %s: %s -> %s\n", run["presentation"].get<std::string>().c_str(),
                 run["plan"].dump().c_str(), run["lifted"].get<bool>() ? "lifted" : "not lifted");
  });
  const json& runs = out["runs"];
  if (o.json) {
    std::cout << out.dump() << '\n';
  } else {
    for (const auto& r : runs) {
      std::printf("%-20s plan:", r["presentation"].get<std::string>().c_str());
      for (const auto& a : r["plan"]) std::printf(" %s", a.get<std::string>().c_str());
      std::printf("  -> %s (replans %d)\n", r["lifted"].get<bool>() ? "lifted" : "NOT lifted", r["replans"].get<int>());
    }
  }
  return 0;
}

json searchtrack_experiment(const SearchTrackOptions_& o, db::Store* store,
                            const std::function<void(const json&)>& progress) {
  const sim::Scene scene = sim::load_scene(scene_file(o.data_dir, o.scene));
  sim::SearchTrackWorld world(scene);
  const auto& c = scene.camera;
  skills::SearchTrackSchema schema(skills::SearchDistribution(c.pan_limits, c.tilt_limits, 20, 12));
  Rng rng = make_rng(o.seed, Stream::SearchTrack);
  json curve = json::array(), tracked = json::array();
  json policy;
  const int total = std::max(o.trials, o.presentations);
  const json parameters = {
      {"trials", o.trials}, {"presentations", o.presentations}, {"seed", o.seed}, {"scene", o.scene}};
  std::optional<std::int64_t> experiment_id;
  if (store) experiment_id = store->begin_experiment("searchtrack", parameters);
  for (int i = 0; i < total && !o.stop.should_stop(); ++i) {
    std::optional<std::int64_t> trial_id;
    if (store) {
      json trial_parameters = parameters;
      trial_parameters["presentation"] = i + 1;
      // One learner runs through every presentation: the root seed and the index reproduce it.
      trial_id = store->begin_trial(
          batch_trial(experiment_id, std::nullopt, o.scene, "searchtrack", trial_parameters, o.seed));
    }
    const skills::SearchTrackTrial t = schema.run_trial(world, rng, true);
    curve.push_back(t.steps);
    tracked.push_back(t.tracked);
    if (trial_id)
      store->finish_trial(*trial_id, db::RunStatus::Succeeded, std::nullopt,
                          {{"steps", t.steps},
                           {"samples", t.samples},
                           {"tracked", t.tracked},
                           {"end", std::string(1, control::to_char(t.end))}});
    if (i + 1 == o.trials) policy = schema.policy_json();
    if (progress && ((i + 1) % 5 == 0 || i + 1 == total))
      progress({{"presentation", i + 1}, {"presentations", total}, {"steps", t.steps}, {"tracked", t.tracked}});
  }
  // Where the cues appear, seen as head angles, and how much of what M learned lies near each.
  json cues = json::array();
  double near_total = 0;
  for (const auto& k : scene.motion_cues->mixture) {
    const auto angles = world.angles_toward(k.mean);
    const double mass = schema.distribution().mass_within(angles, 0.15, true);
    near_total += mass;
    cues.push_back(
        {{"weight", k.weight}, {"table_xy", k.mean}, {"pan_tilt", angles}, {"learned_mass_within_0.15_rad", mass}});
  }
  json out = {{"experiment", "searchtrack"},
              {"seed", o.seed},
              {"trials", o.trials},
              {"policy", policy},
              {"learning_curve", curve},
              {"tracked", tracked},
              {"cues", cues},
              {"learned_mass_near_cues", near_total},
              {"search_distribution", schema.distribution().to_json()}};
  finish_experiment(store, experiment_id, out);
  return out;
}

int run_searchtrack(const SearchTrackOptions_& o) {
  const std::unique_ptr<db::Store> store = open_store(o.db);
  const json out = searchtrack_experiment(o, store.get(), [](const json& p) {
    std::fprintf(stderr, "searchtrack: presentation %d/%d  steps %d  %s\n", p["presentation"].get<int>(),
                 p["presentations"].get<int>(), p["steps"].get<int>(),
                 p["tracked"].get<bool>() ? "tracked" : "not tracked");
  });
  const json& policy = out["policy"];
  const json& curve = out["learning_curve"];
  const int total = int(curve.size());
  const double near_total = out["learned_mass_near_cues"];
  if (o.json) {
    std::cout << out.dump() << '\n';
  } else {
    std::printf("SEARCHTRACK policy after %d trials:\n", o.trials);
    for (const auto& [state, action] : policy.items())
      std::printf("  %s -> %s\n", state.c_str(), action.get<std::string>().c_str());
    std::printf("steps to track per presentation:");
    for (const auto& s : curve) std::printf(" %d", s.get<int>());
    std::printf(
        "\nsearch distribution after %d presentations: %.0f%% of the learned mass within 0.15 rad of the cue "
        "positions\n",
        total, 100 * near_total);
  }
  return 0;
}

int run_export_pomdp(const ExportPomdpOptions& o) {
  const auto model = resolve_model(o.model, o.data_dir, nullptr).model;
  ObjectPomdp task = o.task == "recognize" ? ObjectPomdp::recognition(*model)
                     : o.task == "goal"
                         ? ObjectPomdp::goal(*model, parse_goal(*model, o.goal))
                         : throw std::invalid_argument("--task: expected recognize or goal, got '" + o.task + "'");
  std::cout << "# aspectlab export-pomdp --model " << o.model << " --task " << o.task
            << (o.task == "goal" ? " --goal " + o.goal : "") << "\n# task " << task.key() << '\n'
            << pomdp::format_pomdp(task.pomdp());
  return 0;
}

}  // namespace aspectlab::server
