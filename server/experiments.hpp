// Batch experiments run from the command line (`aspectlab experiment NAME`), with their
// results optionally stored in the same SQLite file the server reads.
#pragma once
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <functional>
#include <memory>

#include <nlohmann/json.hpp>

#include "core/experiment/recognition_experiment.hpp"
#include "core/plan/planner_registry.hpp"
#include "core/task/event_sink.hpp"
#include "db/store.hpp"
#include "db/trial_recorder.hpp"

namespace aspectlab::server {

const std::vector<NamedEntry>& experiment_names();

// The row of one trial of a batch experiment (its git version and host filled in).
db::NewTrial batch_trial(std::optional<std::int64_t> experiment_id, std::optional<std::int64_t> model_id,
                         const std::string& scenario, const std::string& planner, const nlohmann::json& parameters,
                         std::uint64_t seed);

// The store an experiment writes to, when --db names one.
std::unique_ptr<db::Store> open_store(const std::optional<std::string>& file);
// With a store, records `out` as the experiment's findings and adds its experiment_id to it.
void finish_experiment(db::Store* store, std::optional<std::int64_t> experiment_id, nlohmann::json& out);

// The hooks of a batch of recognition trials: each trial stored (when there is a store) under
// the row `row` gives for its seed, the running summary kept, `after` told of each trial.
class RecordedTrials {
 public:
  RecordedTrials(db::Store* store, const ObjectModel& model, std::function<db::NewTrial(std::uint64_t)> row,
                 std::function<void(int index, const RecognitionSummary& so_far)> after = {});
  TrialHooks hooks();
  // The actions of the trial now running (or last run), in order.
  const std::vector<std::size_t>& actions() const { return actions_.actions; }

 private:
  struct ActionLog final : EventSink {
    std::vector<std::size_t> actions;
    void on_step(const Step& s) override {
      if (s.action) actions.push_back(*s.action);
    }
  };
  db::Store* store_;
  const ObjectModel& model_;
  std::function<db::NewTrial(std::uint64_t)> row_;
  std::function<void(int, const RecognitionSummary&)> after_;
  ActionLog actions_;
  std::unique_ptr<db::TrialRecorder> recorder_;
  std::unique_ptr<FanoutSink> sinks_;
  RecognitionSummary running_;
};

struct BoxRecognitionOptions {
  std::string planner = "mi";
  std::string filter = "bayes";
  int trials = 100;
  std::uint64_t seed = 1;
  int max_actions = 20;
  double threshold = 0.99;
  std::optional<std::string> db;    // store trials here
  std::string model = "two-boxes";  // --model FILE|NAME|ID (server/model_source.hpp)
  std::string world = "model";      // model | sim
  std::string scene = "two-boxes";  // the sim world's scene (a name under data/scenes or a file)
  std::string data_dir;
  bool json = false;
};

// Returns the process exit status; prints progress on stderr and the result on stdout.
int run_box_recognition(const BoxRecognitionOptions& o);

struct BoxGoalOptions {
  std::string goal = "tag4";  // a program (TRACK-tag4) or its tag shorthand, optionally =+ or =-
  std::string planner = "pomdp";
  std::string object = "box1";  // the box that has the goal face
  int trials = 100;
  std::uint64_t seed = 1;
  int max_actions = 30;
  std::optional<std::string> db;
  std::string model = "two-boxes";
  std::string world = "model";
  std::string scene = "two-boxes";
  std::string data_dir;
  bool json = false;
};
// The goal task of Sec. 5.2.1: act until the goal program state is observed.
int run_box_goal(const BoxGoalOptions& o);

struct MalletLiftOptions {
  std::uint64_t seed = 1;
  std::string model = "mallet";  // --model FILE|NAME|ID
  std::string scene = "mallet";
  std::string filter = "bayes";
  std::optional<std::string> db;
  std::string data_dir;
  bool json = false;
  Termination stop;  // a server task's cancel
};
// Figs. 3.4-3.5: lift the mallet from both presentations by planning on its ATG in the sim world.
int run_mallet_lift(const MalletLiftOptions& o);
// The same, as a result object; trials go to `store` when given. `progress` hears each run.
nlohmann::json mallet_lift_experiment(const MalletLiftOptions& o, db::Store* store,
                                      const std::function<void(const nlohmann::json&)>& progress = {});

struct SearchTrackOptions_ {
  int trials = 25;         // learning trials behind the policy
  int presentations = 50;  // the search distribution is reported after this many
  std::uint64_t seed = 1;
  std::string scene = "mallet";
  std::optional<std::string> db;
  std::string data_dir;
  bool json = false;
  Termination stop;  // a server task's cancel: checked between presentations
};
// Fig. 2.1: SEARCHTRACK learned on the pan/tilt head; each presentation is a trial in `store`.
int run_searchtrack(const SearchTrackOptions_& o);
nlohmann::json searchtrack_experiment(const SearchTrackOptions_& o, db::Store* store,
                                      const std::function<void(const nlohmann::json&)>& progress = {});

struct ExportPomdpOptions {
  std::string model = "two-boxes";  // a scenario name or a model file
  std::string task = "recognize";   // recognize | goal
  std::string goal = "tag4";
  std::string data_dir;
};
int run_export_pomdp(const ExportPomdpOptions& o);

}  // namespace aspectlab::server
