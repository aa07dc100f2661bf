#include "app/policy_cache.hpp"

#include <spdlog/spdlog.h>

namespace aspectlab::app {

PolicyProvider stored_policies(db::Store& store, std::int64_t model_id, PolicySolveSettings settings, Termination stop,
                               std::function<void(const pomdp::SolverProgress&)> progress) {
  return [&store, model_id, settings = std::move(settings), stop = std::move(stop), progress = std::move(progress)](
             const ObjectModel&, const ObjectPomdp& task) {
    const std::string solver = settings.key().dump();
    if (auto cached = store.policy(model_id, task.key(), solver))
      return std::make_shared<const pomdp::Policy>(pomdp::Policy::from_json(cached->body));
    const PolicySolve r = solve_task_policy(task, settings, stop, progress);
    spdlog::info("solved {} for model {}: [{:.4f}, {:.4f}] after {} backups ({:.2f} s), {}, {} alpha vectors",
                 task.key(), model_id, r.final.lower, r.final.upper, r.final.backups, r.final.time_s,
                 pomdp::to_string(r.status), r.policy->size());
    if (r.complete()) store.put_policy(model_id, task.key(), solver, r.final.lower, r.final.upper, r.policy->to_json());
    return r.policy;
  };
}

}  // namespace aspectlab::app
