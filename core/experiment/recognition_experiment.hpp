// The recognition experiment of Sec. 4.4.1 as a batch: N episodes, each with its own seed
// derived from one root seed (trial i gets trial_seed(root, i)), the object and its pose
// drawn from that seed; summarised as accuracy, mean number of actions and a confusion matrix.
#pragma once
#include <array>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/experiment/information_tally.hpp"
#include "core/experiment/sequence_tally.hpp"
#include "core/plan/planner_registry.hpp"
#include "core/task/episode.hpp"

namespace aspectlab {

class ObjectModel;

// Scored honestly: a trial is correct only when it decided (threshold or RECOGNIZE) on the
// object shown; an undecided trial counts against accuracy over all trials, and has its own
// column in the confusion matrix. Proportions come with 95% Wilson score intervals.
struct RecognitionSummary {
  int trials = 0;
  int correct = 0;
  int undecided = 0;
  long total_actions = 0;
  std::vector<int> actions_histogram;       // [k]: trials that took k actions
  std::vector<std::vector<int>> confusion;  // [truth][recognized], the last column undecided
  SequenceTally sequences;                  // each trial's whole plan, per object shown
  nlohmann::json information;               // InformationTally::to_json of the batch (null: not tallied)

  RecognitionSummary() = default;
  explicit RecognitionSummary(std::size_t objects) : confusion(objects, std::vector<int>(objects + 1, 0)) {}

  double accuracy() const { return trials ? double(correct) / trials : 0.0; }  // over all trials
  double accuracy_decided() const { return decided() ? double(correct) / decided() : 0.0; }
  double undecided_rate() const { return trials ? double(undecided) / trials : 0.0; }
  int decided() const { return trials - undecided; }
  double mean_actions() const { return trials ? double(total_actions) / trials : 0.0; }
  void add(const EpisodeResult& r);
  nlohmann::json to_json(const ObjectModel& m) const;
};

// The 95% Wilson score interval of `successes` in `n` (Wilson 1927): [0, 1] when n is 0.
std::array<double, 2> wilson_interval(int successes, int n, double z = 1.959964);

// Per-trial hooks: where the steps go, and what to do with the result.
struct TrialHooks {
  std::function<EventSink&(int index, std::uint64_t seed)> begin;
  std::function<void(int index, const EpisodeResult&)> end;
  std::function<Presentation(int index)> present;  // unset: the object is drawn from the trial's seed
  std::function<bool(int index)> runs;             // unset: every trial; else only those it takes (a shard's)
};

// The findings of several shards of one batch (each a RecognitionSummary::to_json over its own
// trials, with the experiment's fields beside) as the one batch's: counts added, the proportions,
// intervals and orderings computed again from them. The other fields are the first shard's.
nlohmann::json merge_recognition_findings(const std::vector<nlohmann::json>& shards);

// A batch of episodes through the one loop: trial i gets trial_seed(root, i) (whichever trials
// hooks.runs leaves out, so a shard's trial is the whole batch's); stops early when a trial is
// cancelled. Recognition, goal and ATG batches alike; the hooks keep the score.
void run_trials(World& world, Planner& planner, BeliefFilter& filter, int trials, std::uint64_t root_seed,
                const EpisodeConfig& config, const TrialHooks& hooks);
// What one trial runs on; a batch in parts (one per presentation, say) gives each part its own.
struct TrialRig {
  World& world;
  Planner& planner;
  BeliefFilter& filter;
};
void run_trials(const std::function<TrialRig(int index)>& rig_of, int trials, std::uint64_t root_seed,
                const EpisodeConfig& config, const TrialHooks& hooks);

// The trials themselves, with a planner and a filter the caller made, summarised (with what
// each chosen action told, InformationTally).
RecognitionSummary run_recognition_trials(const ObjectModel& model, World& world, Planner& planner,
                                          BeliefFilter& filter, int trials, std::uint64_t root_seed,
                                          const EpisodeConfig& config, const TrialHooks& hooks);
RecognitionSummary run_recognition_trials(const ObjectModel& model, const std::function<TrialRig(int index)>& rig_of,
                                          int trials, std::uint64_t root_seed, const EpisodeConfig& config,
                                          const TrialHooks& hooks);

RecognitionSummary run_recognition_experiment(const ObjectModel& model, World& world, const std::string& planner,
                                              const std::string& filter, int trials, std::uint64_t root_seed,
                                              const EpisodeConfig& config, const TrialHooks& hooks,
                                              const PolicyProvider& policies = {});

}  // namespace aspectlab
