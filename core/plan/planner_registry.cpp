#include "core/plan/planner_registry.hpp"

#include "core/belief/bayes_filter.hpp"
#include "core/belief/particle_filter.hpp"
#include "core/plan/mi_planner.hpp"
#include "core/plan/policy_solve.hpp"
#include "core/plan/pomdp_planner.hpp"
#include "core/plan/random_planner.hpp"

namespace aspectlab {

const std::vector<NamedEntry>& planner_names() {
  static const std::vector<NamedEntry> names = {
      {"mi",
       "mutual information about the object (Eqs. 4.6-4.10) of the best two actions, the second's discounted by 0.9, "
       "the first executed; up to 3 ahead when two tell nothing or cannot choose"},
      {"mi-state", "as mi, with the information about the whole hidden state (object and aspect)"},
      {"mi-greedy", "the dissertation's one-step greedy mutual information over the state (Eq. 4.10), ties at random"},
      {"random", "an action drawn uniformly at random (baseline)"},
      {"pomdp",
       "the recognition POMDP of Sec. 5.2.2 (reward Eq. 5.5, Sink Eq. 5.4) solved by HSVI2; recognises by its "
       "RECOGNIZE actions"},
      {"pomdp-tuned", "as pomdp, with a reward of +10 / -100 for a right / wrong RECOGNIZE and -0.5 per action"},
  };
  return names;
}

const std::vector<NamedEntry>& filter_names() {
  static const std::vector<NamedEntry> names = {
      {"bayes", "exact discrete Bayes filter (Eqs. 4.1-4.2); also called exact"},
      {"particles", "particle filter: sequential importance resampling over (object, aspect), 2000 particles"}};
  return names;
}

std::shared_ptr<const pomdp::Policy> solve_policy(const ObjectPomdp& task) { return solve_task_policy(task).policy; }

MiLookahead lab_mi_lookahead() { return {.horizon = 2, .max_depth = 3, .discount = 0.9, .dropped_share = 0.01}; }

bool is_planner(const std::string& name) {
  for (const NamedEntry& e : planner_names())
    if (e.name == name) return true;
  return false;
}

std::unique_ptr<Planner> make_planner(const std::string& name, const ObjectModel& m, const PolicyProvider& policies) {
  if (name == "pomdp" || name == "pomdp-tuned") {
    auto task = std::make_shared<const ObjectPomdp>(
        ObjectPomdp::recognition(m, name == "pomdp" ? RecognitionRewards{} : RecognitionRewards::tuned()));
    auto policy = policies ? policies(m, *task) : solve_policy(*task);
    return std::make_unique<PomdpPlanner>(std::move(task), std::move(policy));
  }
  if (name == "mi")
    return std::make_unique<MiPlanner>(m, InformationTarget::Object, std::vector<bool>{}, lab_mi_lookahead());
  if (name == "mi-state")
    return std::make_unique<MiPlanner>(m, InformationTarget::State, std::vector<bool>{}, lab_mi_lookahead());
  if (name == "mi-greedy")
    return std::make_unique<MiPlanner>(m, InformationTarget::State, std::vector<bool>{}, MiLookahead::one_step());
  if (name == "random") return std::make_unique<RandomPlanner>(m.num_actions());
  return nullptr;
}

std::unique_ptr<BeliefFilter> make_filter(const std::string& name, const ObjectModel& m) {
  if (name == "bayes" || name == "exact") return std::make_unique<BayesFilter>(m);
  if (name == "particles") return std::make_unique<ParticleFilter>(m);
  return nullptr;
}

}  // namespace aspectlab
