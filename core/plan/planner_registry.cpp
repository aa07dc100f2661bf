#include "core/plan/planner_registry.hpp"

#include "core/belief/bayes_filter.hpp"
#include "core/plan/mi_planner.hpp"
#include "core/plan/random_planner.hpp"

namespace aspectlab {

const std::vector<NamedEntry>& planner_names() {
  static const std::vector<NamedEntry> names = {
      {"mi", "greedy mutual information over the hidden state (Eqs. 4.6-4.10)"},
      {"mi-object", "greedy mutual information over the object's identity only"},
      {"random", "an action drawn uniformly at random (baseline)"},
  };
  return names;
}

const std::vector<NamedEntry>& filter_names() {
  static const std::vector<NamedEntry> names = {{"bayes", "exact discrete Bayes filter (Eqs. 4.1-4.2)"}};
  return names;
}

std::unique_ptr<Planner> make_planner(const std::string& name, const ObjectModel& m) {
  if (name == "mi") return std::make_unique<MiPlanner>(m, InformationTarget::State);
  if (name == "mi-object") return std::make_unique<MiPlanner>(m, InformationTarget::Object);
  if (name == "random") return std::make_unique<RandomPlanner>(m.num_actions());
  return nullptr;
}

std::unique_ptr<BeliefFilter> make_filter(const std::string& name, const ObjectModel& m) {
  if (name == "bayes") return std::make_unique<BayesFilter>(m);
  return nullptr;
}

}  // namespace aspectlab
