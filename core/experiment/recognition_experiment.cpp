#include "core/experiment/recognition_experiment.hpp"

#include <stdexcept>

#include "core/model/object_model.hpp"
#include "core/plan/planner_registry.hpp"

namespace aspectlab {

void RecognitionSummary::add(const EpisodeResult& r) {
  ++trials;
  correct += r.correct ? 1 : 0;
  total_actions += r.actions;
  confusion[r.truth][r.recognized] += 1;
}

nlohmann::json RecognitionSummary::to_json(const ObjectModel& m) const {
  nlohmann::json conf = nlohmann::json::object();
  for (std::size_t t = 0; t < m.num_objects(); ++t)
    for (std::size_t r = 0; r < m.num_objects(); ++r) conf[m.objects[t].name][m.objects[r].name] = confusion[t][r];
  return {{"trials", trials}, {"accuracy", accuracy()}, {"mean_actions", mean_actions()}, {"confusion", conf}};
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
  RecognitionSummary summary;
  summary.confusion.assign(model.num_objects(), std::vector<int>(model.num_objects(), 0));
  TrialHooks scored = hooks;
  scored.end = [&](int i, const EpisodeResult& r) {
    summary.add(r);
    if (hooks.end) hooks.end(i, r);
  };
  run_trials(world, planner, filter, trials, root_seed, config, scored);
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
    if (r.reason == StopReason::Cancelled || r.reason == StopReason::Deadline) break;
  }
}

}  // namespace aspectlab
