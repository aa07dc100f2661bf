#include "app/experiments.hpp"

#include <cstdarg>

#include <cstdio>
#include <iostream>
#include <memory>

#include "app/catalog.hpp"
#include "app/experiment_registry.hpp"
#include "app/model_source.hpp"
#include "app/policy_cache.hpp"
#include "app/worlds.hpp"
#include "core/experiment/recognition_experiment.hpp"
#include "core/model/atg.hpp"
#include "core/model/model_json.hpp"
#include "core/plan/atg_planner.hpp"
#include "core/plan/object_pomdp.hpp"
#include "core/plan/pomdp_planner.hpp"
#include "core/pomdp/pomdp_format.hpp"
#include "core/skills/searchtrack.hpp"
#include "db/trial_recorder.hpp"
#include "sim/searchtrack_world.hpp"
#include "sim/sim_world.hpp"

namespace aspectlab::app {

using nlohmann::json;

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

std::optional<std::int64_t> begin_experiment(const ExperimentContext& ctx, const std::string& name,
                                             const json& parameters) {
  if (ctx.experiment_id) return ctx.experiment_id;
  if (!ctx.store) return std::nullopt;
  return ctx.store->begin_experiment(name, parameters);
}

void finish_experiment(const ExperimentContext& ctx, std::optional<std::int64_t> experiment_id, json& out) {
  if (experiment_id) out["experiment_id"] = *experiment_id;
  if (ctx.shard) {
    out["shard"] = ctx.shard->text();
    return;
  }
  finish_experiment(ctx.store, experiment_id, out);
}

RecordedTrials::RecordedTrials(const ExperimentContext& ctx, const ObjectModel& model,
                               std::function<db::NewTrial(std::uint64_t)> row,
                               std::function<void(int, const RecognitionSummary&)> after)
    : RecordedTrials(ctx.store, model, std::move(row), std::move(after)) {
  shard_ = ctx.shard;
}

RecordedTrials::RecordedTrials(db::Store* store, const ObjectModel& model,
                               std::function<db::NewTrial(std::uint64_t)> row,
                               std::function<void(int, const RecognitionSummary&)> after)
    : store_(store), model_(model), row_(std::move(row)), after_(std::move(after)), running_(model.num_objects()) {}

TrialHooks RecordedTrials::hooks() {
  TrialHooks h;
  h.begin = [this](int index, std::uint64_t seed) -> EventSink& {
    if (!store_) return nobody_;
    db::NewTrial row = row_(seed);
    if (shard_) row.trial_index = index;  // a place per experiment: some run several batches under one
    recorder_ = std::make_unique<db::TrialRecorder>(*store_, model_, row);
    return *recorder_;
  };
  if (shard_) h.runs = [shard = *shard_](int i) { return shard.takes(i); };
  h.end = [this](int i, const EpisodeResult& r) {
    if (recorder_) recorder_->finish(r);
    recorder_.reset();
    running_.add(r);
    if (after_) after_(i, running_);
  };
  return h;
}

Parameter seed_parameter() {
  return integer_parameter("seed", 1, "root seed; trial i uses a seed derived from it", 0, INT64_MAX);
}

Parameter trials_parameter(int default_trials, int max, std::string description) {
  return integer_parameter("trials", default_trials, std::move(description), 1, max);
}

Parameter threshold_parameter() {
  return number_parameter("threshold", 0.99, "stop when max P(object) reaches this", 0.5, 1.0);
}

namespace {
std::vector<std::string> names_of(const std::vector<NamedEntry>& entries) {
  std::vector<std::string> out;
  for (const NamedEntry& e : entries) out.push_back(e.name);
  return out;
}
}  // namespace

Parameter planner_parameter(std::string default_planner) {
  return {.name = "planner",
          .type = Parameter::Type::String,
          .default_value = std::move(default_planner),
          .description = "the planner",
          .choices = names_of(planner_names())};
}

Parameter filter_parameter() {
  std::vector<std::string> names = names_of(filter_names());
  names.push_back("exact");  // the Bayes filter by its other name
  return {.name = "filter",
          .type = Parameter::Type::String,
          .default_value = "bayes",
          .description = "belief filter (exact is bayes by its other name)",
          .choices = names};
}

Parameter model_parameter(std::string default_model, const std::string& more) {
  return {.name = "model",
          .type = Parameter::Type::String,
          .default_value = std::move(default_model),
          .description =
              "the object model: a file, a name under data/models, a stored model id or stored:NAME (its newest "
              "version; with a store); "
              "over REST a name or an id only" +
              more,
          .rest_pattern = "^[a-z0-9_-]+$"};
}

Parameter world_parameter() {
  return {.name = "world",
          .type = Parameter::Type::String,
          .default_value = "model",
          .description = "model (sample the object model) | sim (physics, robot, camera)",
          .choices = world_names()};
}

Parameter scene_parameter(std::string default_scene, std::string description) {
  return {.name = "scene",
          .type = Parameter::Type::String,
          .default_value = std::move(default_scene),
          .description = std::move(description),
          .rest_pattern = "^[a-z0-9_-]+$"};
}

Parameter presented_parameter(std::string default_regions) {
  return {.name = "presented",
          .type = Parameter::Type::String,
          .default_value = std::move(default_regions),
          .description =
              "where the object is presented: a placement region of the scene (e.g. far), a comma list "
              "(trial i in the (i mod n)-th), or any; the belief starts from the model's prior for it",
          .rest_pattern = "^[a-z0-9_-]+(,[a-z0-9_-]+)*$"};
}

TrialHooks presented_hooks(TrialHooks base, const std::vector<PresentationPart>& parts) {
  base.present = [present = base.present, &parts](int i) {
    Presentation p = present ? present(i) : Presentation{};
    p.region = parts[std::size_t(i) % parts.size()].region;
    return p;
  };
  return base;
}

std::function<TrialRig(int)> rig_of_trial(std::vector<PartRig>& rigs) {
  return [&rigs](int i) {
    PartRig& r = rigs[std::size_t(i) % rigs.size()];
    return TrialRig{*r.world, *r.planner, *r.filter};
  };
}

std::vector<PartRig> part_rigs(const std::vector<PresentationPart>& parts,
                               const std::function<PartRig(const ObjectModel&)>& make) {
  std::vector<PartRig> rigs;
  for (const PresentationPart& part : parts) rigs.push_back(make(*part.model));
  return rigs;
}

std::vector<PresentationPart> presentation_parts(const std::string& presented,
                                                 const std::shared_ptr<const ObjectModel>& model) {
  if (presented == "any") return {{std::nullopt, model}};
  std::vector<std::string> regions;
  for (std::size_t from = 0;;) {
    const std::size_t comma = presented.find(',', from);
    regions.push_back(presented.substr(from, comma - from));
    if (regions.back().empty())
      throw ParameterError::about_field("presented", "invalid_value", "has an empty region name: '" + presented + "'");
    if (comma == std::string::npos) break;
    from = comma + 1;
  }
  bool per_region = false;
  for (const ObjectClass& o : model->objects) per_region = per_region || !o.prior_when_presented.empty();
  std::vector<PresentationPart> parts;
  for (const std::string& region : regions) {
    std::shared_ptr<const ObjectModel> view = model;
    if (per_region) {
      try {
        view = std::make_shared<const ObjectModel>(presented_in(*model, region));
      } catch (const std::invalid_argument& e) {
        throw ParameterError::about_field("presented", "invalid_value", std::string("names a region: ") + e.what());
      }
    }
    parts.push_back({region, std::move(view)});
  }
  return parts;
}

PolicyProvider lab_policies(const ExperimentContext& ctx, std::optional<std::int64_t> model_id) {
  if (ctx.store && model_id) return stored_policies(*ctx.store, *model_id, {}, ctx.stop);
  return [stop = ctx.stop](const ObjectModel&, const ObjectPomdp& task) {
    return solve_task_policy(task, {}, stop).policy;
  };
}

std::string format(const char* fmt, ...) {
  va_list args;
  va_start(args, fmt);
  va_list copy;
  va_copy(copy, args);
  const int n = std::vsnprintf(nullptr, 0, fmt, copy);
  va_end(copy);
  std::string s(std::size_t(std::max(n, 0)), '\0');
  std::vsnprintf(s.data(), s.size() + 1, fmt, args);
  va_end(args);
  return s;
}

std::string scoring_text(const json& r) {
  return format("accuracy      %.3f  [%.3f, %.3f] over all %d trials\n", r["accuracy"].get<double>(),
                r["accuracy_ci95"][0].get<double>(), r["accuracy_ci95"][1].get<double>(), r["trials"].get<int>()) +
         format("undecided     %d (%.1f%%)\n", r["undecided"].get<int>(), 100 * r["undecided_rate"].get<double>()) +
         format("decided       accuracy %.3f  [%.3f, %.3f]\n", r["accuracy_decided"].get<double>(),
                r["accuracy_decided_ci95"][0].get<double>(), r["accuracy_decided_ci95"][1].get<double>());
}

std::string sequences_text(const json& sequences, std::size_t top) {
  std::string s = format("most frequent plans (%zu distinct)\n", sequences.size());
  for (std::size_t i = 0; i < std::min(top, sequences.size()); ++i) {
    const json& row = sequences[i];
    const std::string plan = row["sequence"].get<std::string>();
    s += format("%6d  %-8s %s\n", row["trials"].get<int>(), row["object"].get<std::string>().c_str(),
                plan.empty() ? "(no action)" : plan.c_str());
  }
  return s;
}

std::string confusion_table(const json& conf) {
  std::string s = format("%-10s", "truth");
  for (const auto& [name, _] : conf.begin().value().items()) s += format("%10s", name.c_str());
  s += "\n";
  for (const auto& [truth, row] : conf.items()) {
    s += format("%-10s", truth.c_str());
    for (const auto& [_, n] : row.items()) s += format("%10d", n.get<int>());
    s += "\n";
  }
  return s;
}

GoalSpec parse_goal(const ObjectModel& m, std::string goal) {
  GoalSpec g;
  if (auto eq = goal.find('='); eq != std::string::npos) {
    const std::string v = goal.substr(eq + 1);
    if (v != "+" && v != "-")
      throw ParameterError("goal", "invalid_value",
                           "goal: expected PROGRAM, PROGRAM=+ or PROGRAM=-, got '" + goal + "'");
    g.gamma = v == "+" ? Gamma::Plus : Gamma::Minus;
    goal = goal.substr(0, eq);
  }
  auto p = m.find_program(goal);
  if (!p) p = m.find_program("TRACK-" + goal);
  if (!p)
    throw ParameterError("goal", "invalid_value",
                         "goal: model '" + m.name + "' has no program '" + goal + "' (nor TRACK-" + goal + ")");
  g.program = *p;
  return g;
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

}  // namespace aspectlab::app
