#include "core/plan/policy_solve.hpp"

namespace aspectlab {

PolicySolve solve_task_policy(const ObjectPomdp& task, const PolicySolveSettings& settings, const Termination& stop,
                              std::function<void(const pomdp::SolverProgress&)> progress) {
  pomdp::SolverOptions o;
  pomdp::set_algorithm(o, settings.algorithm);
  o.precision = settings.precision;
  o.closed_policy = settings.closed_policy;
  o.merged_observation_mass = settings.merged_observation_mass;
  o.stop = stop.with_work(settings.backups);
  o.progress = std::move(progress);
  pomdp::SolveResult r = pomdp::solve_hsvi(task.pomdp(), o);
  PolicySolve out;
  out.status = r.status;
  out.final = r.final;
  out.policy = std::make_shared<const pomdp::Policy>(std::move(r.policy));
  return out;
}

}  // namespace aspectlab
