#include "server/policy_cache.hpp"

#include <spdlog/spdlog.h>

#include "core/plan/object_pomdp.hpp"
#include "core/pomdp/hsvi.hpp"

namespace aspectlab::server {

PolicyProvider stored_policies(db::Store& store, std::int64_t model_id, double solve_seconds,
                               std::function<void(const pomdp::SolverProgress&)> progress) {
  return [&store, model_id, solve_seconds, progress](const ObjectModel&, const ObjectPomdp& task) {
    const std::string solver =
        nlohmann::json({{"algorithm", pomdp::kDefaultAlgorithm}, {"timeout_s", solve_seconds}, {"precision", 1e-3}})
            .dump();
    if (auto cached = store.policy(model_id, task.key(), solver))
      return std::make_shared<const pomdp::Policy>(pomdp::Policy::from_json(cached->body));
    pomdp::SolverOptions o;
    o.timeout_s = solve_seconds;
    o.precision = 1e-3;
    pomdp::set_algorithm(o, pomdp::kDefaultAlgorithm);
    o.progress = progress;
    const pomdp::SolveResult r = pomdp::solve_hsvi(task.pomdp(), o);
    spdlog::info("solved {} for model {}: [{:.4f}, {:.4f}] in {:.2f} s, {} alpha vectors", task.key(), model_id,
                 r.final.lower, r.final.upper, r.final.time_s, r.policy.size());
    store.put_policy(model_id, task.key(), solver, r.final.lower, r.final.upper, r.policy.to_json());
    return std::make_shared<const pomdp::Policy>(r.policy);
  };
}

}  // namespace aspectlab::server
