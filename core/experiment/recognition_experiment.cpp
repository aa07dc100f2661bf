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
  run_trials(world, planner, filter, trials, root_seed, config, scored);
  summary.information = information.to_json();
  return summary;
}

void run_trials(World& world, Planner& planner, BeliefFilter& filter, int trials, std::uint64_t root_seed,
                const EpisodeConfig& config, const TrialHooks& hooks) {
  NullSink nobody;
  for (int i = 0; i < trials && !config.stop.should_stop(); ++i) {
    const std::uint64_t seed = trial_seed(root_seed, std::uint64_t(i));
    EventSink& sink = hooks.begin ? hooks.begin(i, seed) : nobody;
    const Presentation presentation = hooks.present ? hooks.present(i) : Presentation{};
    const EpisodeResult r = run_episode(world, filter, planner, sink, presentation, seed, config);
    if (hooks.end) hooks.end(i, r);
  }
}

}  // namespace aspectlab
