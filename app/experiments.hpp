// What the experiments (app/experiments/*.cpp, one file each, registered in
// app/experiment_registry.hpp) share: their trial rows and stored trials, their common
// parameter declarations, the lab's policy provider, the goal syntax, text formatting.
#pragma once
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <functional>
#include <memory>

#include <nlohmann/json.hpp>

#include "app/experiment_registry.hpp"
#include "core/experiment/recognition_experiment.hpp"
#include "core/plan/object_pomdp.hpp"
#include "core/plan/planner_registry.hpp"
#include "core/task/event_sink.hpp"
#include "db/store.hpp"
#include "db/trial_recorder.hpp"

namespace aspectlab::app {

struct ExperimentContext;
struct Parameter;

// The row of one trial (of a batch experiment, or none), its git version and host filled in.
db::NewTrial batch_trial(std::optional<std::int64_t> experiment_id, std::optional<std::int64_t> model_id,
                         const std::string& scenario, const std::string& planner, const nlohmann::json& parameters,
                         std::uint64_t seed);

// The store an experiment writes to, when --db names one.
std::unique_ptr<db::Store> open_store(const std::optional<std::string>& file);
// With a store, records `out` as the experiment's findings and adds its experiment_id to it.
void finish_experiment(db::Store* store, std::optional<std::int64_t> experiment_id, nlohmann::json& out);
// The same for an experiment that may run as a shard: a shard's run stores under the experiment
// its command joined, and leaves the experiment's end to that command (it merges the shards).
std::optional<std::int64_t> begin_experiment(const ExperimentContext& ctx, const std::string& name,
                                             const nlohmann::json& parameters);
void finish_experiment(const ExperimentContext& ctx, std::optional<std::int64_t> experiment_id, nlohmann::json& out);

// The hooks of a batch of recognition trials: each trial stored (when there is a store) under
// the row `row` gives for its seed, the running summary kept, `after` told of each trial.
class RecordedTrials {
 public:
  RecordedTrials(db::Store* store, const ObjectModel& model, std::function<db::NewTrial(std::uint64_t)> row,
                 std::function<void(int index, const RecognitionSummary& so_far)> after = {});
  // The context's store and shard: only the shard's trials run, each stored with its place.
  RecordedTrials(const ExperimentContext& ctx, const ObjectModel& model, std::function<db::NewTrial(std::uint64_t)> row,
                 std::function<void(int index, const RecognitionSummary& so_far)> after = {});
  TrialHooks hooks();

 private:
  db::Store* store_;
  const ObjectModel& model_;
  std::function<db::NewTrial(std::uint64_t)> row_;
  std::function<void(int, const RecognitionSummary&)> after_;
  std::optional<Shard> shard_;
  NullSink nobody_;
  std::unique_ptr<db::TrialRecorder> recorder_;
  RecognitionSummary running_;
};

// Parameters several experiments declare alike.
Parameter seed_parameter();
Parameter trials_parameter(int default_trials, int max, std::string description = "number of trials");
Parameter threshold_parameter();  // the belief at which a recognition trial stops
Parameter planner_parameter(std::string default_planner);
Parameter filter_parameter();
Parameter model_parameter(std::string default_model, const std::string& more = "");
Parameter world_parameter();
Parameter scene_parameter(std::string default_scene,
                          std::string description = "the sim world's scene: a name under data/scenes or a file");

// --presented: where each trial's object is presented: a placement region of the scene, a comma
// list of them (trial i in the (i mod n)-th), or "any" (where the scene puts it).
Parameter presented_parameter(std::string default_regions);
// A batch in parts, one per presentation region of --presented (trial i in the (i mod n)-th):
// the model as it stands for that region (presented_in; the model itself when it has one prior
// for every presentation). Throws ParameterError on "presented" for a region no object of a
// model with per-region priors was presented in.
struct PresentationPart {
  std::optional<std::string> region;
  std::shared_ptr<const ObjectModel> model;
};
std::vector<PresentationPart> presentation_parts(const std::string& presented,
                                                 const std::shared_ptr<const ObjectModel>& model);
// `base` with each trial presented in its part's region.
TrialHooks presented_hooks(TrialHooks base, const std::vector<PresentationPart>& parts);
// What a part's trials run on, made from its model; trial i runs on part i mod n's.
struct PartRig {
  std::unique_ptr<World> world;
  std::unique_ptr<Planner> planner;
  std::unique_ptr<BeliefFilter> filter;
};
std::function<TrialRig(int index)> rig_of_trial(std::vector<PartRig>& rigs);
// A rig for each part, `make` given the part's model.
std::vector<PartRig> part_rigs(const std::vector<PresentationPart>& parts,
                               const std::function<PartRig(const ObjectModel&)>& make);

// How an experiment's POMDP planners get their policies: cached in the store with it, solved
// here without; either way with the lab's work budget and the context's cancel.
PolicyProvider lab_policies(const ExperimentContext& ctx, std::optional<std::int64_t> model_id);

// --goal PROGRAM, PROGRAM=+ or PROGRAM=-, tagK for TRACK-tagK (throws ParameterError on "goal").
GoalSpec parse_goal(const ObjectModel& m, std::string goal);

// printf into a string; a confusion matrix {truth: {recognised: n}} as a table.
std::string format(const char* fmt, ...) __attribute__((format(printf, 1, 2)));
// The `top` most frequent whole plans of a SequenceTally's JSON, one per line.
std::string sequences_text(const nlohmann::json& sequences, std::size_t top = 6);
std::string confusion_table(const nlohmann::json& confusion);
// A recognition summary's scores: accuracy over all trials and over decided ones, with their
// 95% intervals, and the undecided share.
std::string scoring_text(const nlohmann::json& summary);

struct ExportPomdpOptions {
  std::string model = "two-boxes";  // a scenario name or a model file
  std::string task = "recognize";   // recognize | goal
  std::string goal = "tag4";
  std::string data_dir;
};
int run_export_pomdp(const ExportPomdpOptions& o);

}  // namespace aspectlab::app
