// learn (Sec. 3.3): the robot explores (each episode one object presented in the sim world, the
// label; random manual skills run through the one loop; every observation recorded with each
// program's state) and an object model is learned from the records (core/model/aspect_learning),
// written as a model file (--out) and stored as a new immutable model version (with a store).
// `aspectlab learn` and `aspectlab experiment learn` are the same command.
#include <fstream>

#include "app/experiment_registry.hpp"
#include "app/experiments.hpp"

#include <nlohmann/json.hpp>

#include "app/catalog.hpp"
#include "app/worlds.hpp"
#include "core/belief/no_belief.hpp"
#include "core/experiment/recognition_experiment.hpp"
#include "core/model/aspect_learning.hpp"
#include "core/model/model_json.hpp"
#include "core/plan/random_planner.hpp"
#include "db/store.hpp"
#include "sim/sim_world.hpp"

namespace aspectlab::app {
namespace {

using nlohmann::json;

// What the robot saw, one JSON object per line: the object shown, the episode, the action before
// the observation (null at an episode's start) and every program's state (1 +, 0 -, -1 not read).
void write_records(const std::string& path, const std::vector<InteractionRecord>& records) {
  std::ofstream f(path);
  if (!f) throw std::runtime_error(path + ": cannot write the records");
  for (const InteractionRecord& r : records)
    f << json{{"object", r.object},
              {"episode", r.episode},
              {"action", r.action ? json(*r.action) : json(nullptr)},
              {"gamma", r.gamma},
              {"presented", r.presented}}
             .dump()
      << '\n';
}

json run(const json& p, const ExperimentContext& ctx) {
  const std::uint64_t seed = p["seed"];
  const int episodes = p["episodes"];
  const auto shared = shared_scene(ctx.data_dir, p["scene"]);
  const sim::Scene& scene = *shared;
  // The programs the robot has and the objects it is shown: names only, nothing of any model.
  const ObjectModel skeleton = scene_repertoire(scene);
  sim::SimOptions sim_options;
  sim_options.stop = ctx.stop;
  sim::SimWorld world(shared, skeleton, sim_options);
  std::vector<std::size_t> manual;
  for (std::size_t j = 0; j < skeleton.programs.size(); ++j)
    if (skeleton.programs[j].kind == ProgramKind::Manual) manual.push_back(j);
  // Exploration through the one loop: random manual programs, no model to believe anything
  // with, every observation recorded with the object shown (the label) and the action before it.
  RandomPlanner explore = RandomPlanner::exploring(skeleton.num_actions(), manual, seed);
  NoBelief no_belief(skeleton.objects.size());
  struct Recorder final : EventSink {
    std::vector<InteractionRecord> records;
    std::size_t programs = 0, object = 0;
    int episode = 0;
    std::function<std::string()> presented_region;
    void on_step(const Step& s) override {
      InteractionRecord r;
      r.object = object;
      r.episode = episode;
      // Where the object was presented: the region it stands in before the first action.
      r.presented =
          !records.empty() && records.back().episode == episode ? records.back().presented : presented_region();
      r.action = s.action;
      r.gamma.assign(programs, -1);
      for (const Reading& reading : s.observation.readings)
        r.gamma[reading.program] = reading.gamma == Gamma::Plus ? 1 : 0;
      records.push_back(std::move(r));
    }
  } recorder;
  recorder.programs = skeleton.programs.size();
  recorder.presented_region = [&] { return world.region(); };
  TrialHooks hooks;
  hooks.present = [&](int e) {
    recorder.episode = e;
    recorder.object = std::size_t(e) % skeleton.objects.size();
    return Presentation{.object = recorder.object};
  };
  hooks.begin = [&](int, std::uint64_t) -> EventSink& { return recorder; };
  hooks.end = [&](int e, const EpisodeResult&) {
    if ((e + 1) % 10 == 0 || e + 1 == episodes)
      ctx.progress({{"episodes_done", e + 1}, {"episodes", episodes}, {"observations", recorder.records.size()}});
  };
  EpisodeConfig config;
  config.max_actions = p["steps"];
  config.stop = ctx.stop;
  run_trials(world, explore, no_belief, episodes, seed, config, hooks);
  if (ctx.stop.should_stop()) return json{{"cancelled", true}, {"observations", recorder.records.size()}};
  const std::vector<InteractionRecord>& records = recorder.records;
  if (p.contains("records")) write_records(p["records"], records);
  AspectLearningOptions lo;
  lo.seed = seed;
  lo.progress = [&](const std::string& s) { ctx.progress({{"learning", s}}); };
  // The model-selection curve, as it is drawn: BIC for each number of aspects the mixture tries.
  lo.on_bic = [&](int k, double bic) { ctx.progress({{"aspects_tried", k}, {"bic", bic}}); };
  std::vector<std::string> objects;
  for (const auto& obj : skeleton.objects) objects.push_back(obj.name);
  LearnedModel learned =
      learn_object_model(p.value("name", scene.name + "-learned"), skeleton.programs, objects, records, lo);
  // What reproduces it: `aspectlab learn` with these settings at this version.
  learned.model.provenance = {
      {"method", "learned"},
      {"command",
       format("aspectlab learn --scene %s --seed %llu --episodes %d --steps %d --name %s", scene.name.c_str(),
              (unsigned long long)seed, episodes, p["steps"].get<int>(), learned.model.name.c_str())},
      {"scene", scene.name},
      {"seed", seed},
      {"episodes", episodes},
      {"steps_per_episode", p["steps"]},
      {"observations", records.size()},
      {"exploration", "uniformly random manual programs (RandomPlanner::exploring)"},
      {"learner",
       {{"algorithm",
         "two starts, a Bernoulli mixture by EM (BIC over K) and one aspect per frequent snapshot of the visual "
         "programs, each refined by Baum-Welch over episodes with aspect splits by readings and outcomes; the HMM's "
         "BIC keeps one"},
        {"min_aspects", lo.min_aspects},
        {"max_aspects", lo.max_aspects},
        {"restarts", lo.restarts},
        {"iterations", lo.iterations},
        {"dirichlet", lo.dirichlet}}},
      {"git_version", git_version()}};
  const json body = model_to_json(learned.model);
  std::optional<std::int64_t> id;
  if (ctx.store)
    id = ctx.store->put_model(
        learned.model.name,
        "learned:" + scene.name + ":seed=" + std::to_string(seed) + ":episodes=" + std::to_string(episodes), body);
  const std::optional<std::string> out = p.contains("out") ? std::optional(p["out"].get<std::string>()) : std::nullopt;
  if (out) {
    std::ofstream f(*out);
    if (!f) throw std::runtime_error(*out + ": cannot write the model");
    f << body.dump(1) << '\n';
  }
  const json summary = {{"model", learned.model.name},
                        {"aspects", learned.aspects},
                        {"observations", records.size()},
                        {"episodes", episodes},
                        {"bic", learned.bic},
                        {"bic_by_k", learned.bic_by_k},
                        {"model_id", id ? json(*id) : json(nullptr)},
                        {"out", out ? json(*out) : json(nullptr)}};
  return summary;
}

const ExperimentRegistration registration{{
    .name = "learn",
    .description = "explore in the sim world and learn an object model from what was seen (Sec. 3.3)",
    .parameters = {scene_parameter("two-boxes", "the scene (its model file names the programs and objects)"),
                   integer_parameter("episodes", 240, "presentations", 1, 100'000),
                   integer_parameter("steps", 6, "skills per episode", 1, 100),
                   seed_parameter(),
                   {.name = "name",
                    .type = Parameter::Type::String,
                    .description = "the learned model's name (default: SCENE-learned)",
                    .rest_pattern = "^[a-z0-9_-]+$"},
                   {.name = "out",
                    .type = Parameter::Type::String,
                    .description = "write the learned model file here",
                    .rest = false},
                   {.name = "records",
                    .type = Parameter::Type::String,
                    .description =
                        "write what the robot saw here, one JSON object per line (object, episode, action, gamma)",
                    .rest = false}},
    .run = run,
    .print =
        [](const json& r) {
          if (r.value("cancelled", false)) return std::string("cancelled before learning\n");
          return format("learned %s: %d aspects from %d observations%s\n", r["model"].get<std::string>().c_str(),
                        r["aspects"].get<int>(), r["observations"].get<int>(),
                        r["model_id"].is_null() ? "" : (", stored as model " + r["model_id"].dump()).c_str());
        },
    .progress_line =
        [](const json& p) {
          if (p.contains("learning")) return "learn: " + p["learning"].get<std::string>();
          if (p.contains("aspects_tried")) return std::string();  // the "learning" line said it
          return format("learn: episode %d/%d, %d observations", p["episodes_done"].get<int>(),
                        p["episodes"].get<int>(), p["observations"].get<int>());
        },
}};

}  // namespace

}  // namespace aspectlab::app
