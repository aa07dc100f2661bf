#include "core/experiment/recognition_experiment.hpp"

#include <cmath>
#include <memory>
#include <stdexcept>

#include "core/model/object_model.hpp"
#include "core/plan/planner_registry.hpp"

namespace aspectlab {

void RecognitionSummary::add(const EpisodeResult& r) {
  ++trials;
  correct += r.correct ? 1 : 0;
  undecided += r.decided ? 0 : 1;
  total_actions += r.actions;
  if (r.actions >= 0) {
    if (actions_histogram.size() <= std::size_t(r.actions)) actions_histogram.resize(std::size_t(r.actions) + 1, 0);
    ++actions_histogram[std::size_t(r.actions)];
  }
  const std::size_t column = r.decided ? r.recognized : confusion[r.truth].size() - 1;
  confusion[r.truth][column] += 1;
  sequences.add(r);
}

std::array<double, 2> wilson_interval(int successes, int n, double z) {
  if (n <= 0) return {0.0, 1.0};
  const double p = double(successes) / n, z2 = z * z;
  const double centre = (p + z2 / (2.0 * n)) / (1.0 + z2 / n);
  const double half = z / (1.0 + z2 / n) * std::sqrt(p * (1 - p) / n + z2 / (4.0 * n * n));
  // At p = 0 or 1 the interval ends at p itself; rounding must not put it just inside.
  return {successes == 0 ? 0.0 : std::max(0.0, centre - half), successes == n ? 1.0 : std::min(1.0, centre + half)};
}

nlohmann::json RecognitionSummary::to_json(const ObjectModel& m) const {
  nlohmann::json conf = nlohmann::json::object();
  for (std::size_t t = 0; t < m.num_objects(); ++t) {
    for (std::size_t r = 0; r < m.num_objects(); ++r) conf[m.objects[t].name][m.objects[r].name] = confusion[t][r];
    conf[m.objects[t].name]["undecided"] = confusion[t][m.num_objects()];
  }
  return {{"trials", trials},
          {"correct", correct},
          {"total_actions", total_actions},
          {"accuracy", accuracy()},
          {"accuracy_ci95", wilson_interval(correct, trials)},
          {"undecided", undecided},
          {"undecided_rate", undecided_rate()},
          {"accuracy_decided", accuracy_decided()},
          {"accuracy_decided_ci95", wilson_interval(correct, decided())},
          {"mean_actions", mean_actions()},
          {"actions_histogram", actions_histogram},
          {"confusion", conf},
          {"sequences", sequences.to_json(m)},
          {"information", information}};
}

nlohmann::json merge_recognition_findings(const std::vector<nlohmann::json>& shards) {
  using nlohmann::json;
  if (shards.empty()) throw std::invalid_argument("no shard findings to merge");
  RecognitionSummary s;
  json confusion = json::object(), sequences = json::array(), information = nullptr;
  for (const json& f : shards) {
    s.trials += f.at("trials").get<int>();
    s.correct += f.at("correct").get<int>();
    s.undecided += f.at("undecided").get<int>();
    s.total_actions += f.at("total_actions").get<long>();
    const auto hist = f.at("actions_histogram").get<std::vector<int>>();
    if (s.actions_histogram.size() < hist.size()) s.actions_histogram.resize(hist.size(), 0);
    for (std::size_t k = 0; k < hist.size(); ++k) s.actions_histogram[k] += hist[k];
    for (const auto& [truth, row] : f.at("confusion").items())
      for (const auto& [recognized, n] : row.items())
        if (json& cell = confusion[truth][recognized]; cell.is_null())
          cell = n;
        else
          cell = cell.get<int>() + n.get<int>();
    for (const json& row : f.at("sequences")) sequences.push_back(row);
    if (const json& info = f.value("information", json(nullptr)); info.is_object()) {
      if (information.is_null()) {
        information = info;
        continue;
      }
      information["actions"] = information["actions"].get<long>() + info["actions"].get<long>();
      information["uninformative_actions"] =
          information["uninformative_actions"].get<long>() + info["uninformative_actions"].get<long>();
      information["longest_uninformative_run"] =
          std::max(information["longest_uninformative_run"].get<int>(), info["longest_uninformative_run"].get<int>());
    }
  }
  json out = shards.front();
  out["trials"] = s.trials;
  out["correct"] = s.correct;
  out["total_actions"] = s.total_actions;
  out["accuracy"] = s.accuracy();
  out["accuracy_ci95"] = wilson_interval(s.correct, s.trials);
  out["undecided"] = s.undecided;
  out["undecided_rate"] = s.undecided_rate();
  out["accuracy_decided"] = s.accuracy_decided();
  out["accuracy_decided_ci95"] = wilson_interval(s.correct, s.decided());
  out["mean_actions"] = s.mean_actions();
  out["actions_histogram"] = s.actions_histogram;
  out["confusion"] = confusion;
  out["sequences"] = SequenceTally::merge_json(sequences);
  out["information"] = information;
  return out;
}

RecognitionSummary run_recognition_experiment(const ObjectModel& model, World& world, const std::string& planner_name,
                                              const std::string& filter_name, int trials, std::uint64_t root_seed,
                                              const EpisodeConfig& config, const TrialHooks& hooks,
                                              const PolicyProvider& policies) {
  auto planner = make_planner(planner_name, model, policies);
  if (!planner) throw std::invalid_argument("unknown planner '" + planner_name + "'");
  auto filter = make_filter(filter_name, model);
  if (!filter) throw std::invalid_argument("unknown filter '" + filter_name + "'");
  return run_recognition_trials(model, world, *planner, *filter, trials, root_seed, config, hooks);
}

RecognitionSummary run_recognition_trials(const ObjectModel& model, World& world, Planner& planner,
                                          BeliefFilter& filter, int trials, std::uint64_t root_seed,
                                          const EpisodeConfig& config, const TrialHooks& hooks) {
  return run_recognition_trials(
      model,
      [&](int) {
        return TrialRig{world, planner, filter};
      },
      trials, root_seed, config, hooks);
}

RecognitionSummary run_recognition_trials(const ObjectModel& model, const std::function<TrialRig(int index)>& rig_of,
                                          int trials, std::uint64_t root_seed, const EpisodeConfig& config,
                                          const TrialHooks& hooks) {
  RecognitionSummary summary(model.num_objects());
  InformationTally information(model);
  std::unique_ptr<FanoutSink> both;
  TrialHooks scored = hooks;
  scored.begin = [&](int i, std::uint64_t seed) -> EventSink& {
    information.begin_trial();
    if (!hooks.begin) return information;
    both = std::make_unique<FanoutSink>(std::vector<EventSink*>{&information, &hooks.begin(i, seed)});
    return *both;
  };
  scored.end = [&](int i, const EpisodeResult& r) {
    summary.add(r);
    if (hooks.end) hooks.end(i, r);
  };
  run_trials(rig_of, trials, root_seed, config, scored);
  summary.information = information.to_json();
  return summary;
}

void run_trials(World& world, Planner& planner, BeliefFilter& filter, int trials, std::uint64_t root_seed,
                const EpisodeConfig& config, const TrialHooks& hooks) {
  run_trials([&](int) { return TrialRig{world, planner, filter}; }, trials, root_seed, config, hooks);
}

void run_trials(const std::function<TrialRig(int index)>& rig_of, int trials, std::uint64_t root_seed,
                const EpisodeConfig& config, const TrialHooks& hooks) {
  NullSink nobody;
  for (int i = 0; i < trials && !config.stop.should_stop(); ++i) {
    if (hooks.runs && !hooks.runs(i)) continue;
    const std::uint64_t seed = trial_seed(root_seed, std::uint64_t(i));
    EventSink& sink = hooks.begin ? hooks.begin(i, seed) : nobody;
    const Presentation presentation = hooks.present ? hooks.present(i) : Presentation{};
    const TrialRig rig = rig_of(i);
    const EpisodeResult r = run_episode(rig.world, rig.filter, rig.planner, sink, presentation, seed, config);
    if (hooks.end) hooks.end(i, r);
  }
}

}  // namespace aspectlab
