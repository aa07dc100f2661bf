// searchtrack (Fig. 2.1): the SEARCHTRACK schema learned on Dexter's pan/tilt head: its policy,
// learning curve and search distribution; each presentation is a trial in the store.
#include "core/skills/searchtrack.hpp"
#include "app/experiment_registry.hpp"
#include "app/experiments.hpp"
#include "app/worlds.hpp"
#include "sim/searchtrack_world.hpp"

namespace aspectlab::app {
namespace {

using nlohmann::json;

json run(const json& p, const ExperimentContext& ctx) {
  db::Store* store = ctx.store;
  const std::uint64_t seed = p["seed"];
  const int trials = p["trials"], presentations = p["presentations"];
  const std::string scene_name = p["scene"];
  const sim::Scene scene = sim::load_scene(scene_file(ctx.data_dir, scene_name));
  sim::SearchTrackWorld world(scene);
  const auto& c = scene.camera;
  skills::SearchTrackSchema schema(skills::SearchDistribution(c.pan_limits, c.tilt_limits, 20, 12));
  Rng rng = make_rng(seed, Stream::SearchTrack);
  json curve = json::array(), tracked = json::array();
  json policy, policy_table, policy_graph;
  const int total = std::max(trials, presentations);
  const json& parameters = p;
  std::optional<std::int64_t> experiment_id;
  if (store) experiment_id = store->begin_experiment("searchtrack", parameters);
  for (int i = 0; i < total && !ctx.stop.should_stop(); ++i) {
    std::optional<std::int64_t> trial_id;
    if (store) {
      json trial_parameters = parameters;
      trial_parameters["presentation"] = i + 1;
      // One learner runs through every presentation: the root seed and the index reproduce it.
      trial_id = store->begin_trial(
          batch_trial(experiment_id, std::nullopt, scene_name, "searchtrack", trial_parameters, seed));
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
    if (i + 1 == trials) {
      policy = schema.policy_json();
      policy_table = schema.policy_table();
      policy_graph = schema.policy_graph();
    }
    if ((i + 1) % 5 == 0 || i + 1 == total)
      ctx.progress({{"presentation", i + 1},
                    {"presentations", total},
                    {"steps", t.steps},
                    {"tracked", t.tracked},
                    {"search_distribution", schema.distribution().to_json()}});  // Fig. 2.1b, live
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
  std::string why;
  json out = {{"experiment", "searchtrack"},
              {"seed", seed},
              {"trials", trials},
              {"policy", policy},
              {"learning_curve", curve},
              {"tracked", tracked},
              {"cues", cues},
              {"learned_mass_near_cues", near_total},
              {"prior_share", schema.distribution().prior_share()},
              {"policy_table", policy_table},
              {"policy_graph", policy_graph},
              {"matches_fig_2_1", skills::matches_fig_2_1(policy_table, &why)},
              {"differs_from_fig_2_1", why},
              {"search_distribution", schema.distribution().to_json()}};
  finish_experiment(store, experiment_id, out);
  return out;
}

std::string print(const json& out) {
  const json& curve = out["learning_curve"];
  std::string s =
      format("SEARCHTRACK policy after %d trials (Q-values of S, S◁T, T, T◁S):\n", out["trials"].get<int>());
  for (const auto& row : out["policy_table"]) {
    if (row["greedy"].is_null()) {
      s += format("  %s    never visited\n", row["state"].get<std::string>().c_str());
      continue;
    }
    s += format("  %s -> %-5s %4d visits  Q", row["state"].get<std::string>().c_str(),
                row["greedy"].get<std::string>().c_str(), row["visits"].get<int>());
    for (const auto& [_, q] : row["q"].items()) s += format(" %6.3f", q.get<double>());
    s += "\n";
  }
  s += out["matches_fig_2_1"].get<bool>() ? "as Fig. 2.1 describes it\n"
                                          : "unlike Fig. 2.1: " + out["differs_from_fig_2_1"].get<std::string>() + "\n";
  s += "steps to track per presentation:";
  for (const auto& x : curve) s += format(" %d", x.get<int>());
  s += format(
      "\nsearch distribution after %d presentations: %.0f%% of the learned mass within 0.15 rad of the cue positions; "
      "%.0f%% of the distribution is still the uniform prior\n",
      int(curve.size()), 100 * out["learned_mass_near_cues"].get<double>(), 100 * out["prior_share"].get<double>());
  return s;
}

const ExperimentRegistration registration{{
    .name = "searchtrack",
    .description = "the SEARCHTRACK schema learned on Dexter's pan/tilt head: policy, learning curve, search "
                   "distribution (Fig. 2.1)",
    .parameters = {trials_parameter(25, 10'000, "learning trials behind the reported policy"),
                   integer_parameter("presentations", 50, "presentations behind the reported search distribution", 1,
                                     10'000),
                   seed_parameter(), scene_parameter("mallet", "a scene with a pan/tilt head and motion_cues")},
    .run = run,
    .print = print,
    .progress_line =
        [](const json& p) {
          return format("searchtrack: presentation %d/%d  steps %d  %s", p["presentation"].get<int>(),
                        p["presentations"].get<int>(), p["steps"].get<int>(),
                        p["tracked"].get<bool>() ? "tracked" : "not tracked");
        },
}};

}  // namespace
}  // namespace aspectlab::app
