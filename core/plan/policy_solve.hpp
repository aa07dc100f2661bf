// How the lab solves the POMDP behind a planner (Sec. 5.1.1): the solver, its target gap and a
// work budget in backups, so a model and a task give the same policy on any machine at any load
// (docs/architecture.md, "Termination"). A caller adds its cancel token or a deadline through
// `stop`; a solve cut short by either is reported as such and is not a policy to keep.
#pragma once
#include <cstdint>
#include <functional>
#include <memory>
#include <string>

#include <nlohmann/json.hpp>

#include "core/plan/object_pomdp.hpp"
#include "core/pomdp/hsvi.hpp"

namespace aspectlab {

struct PolicySolveSettings {
  std::string algorithm = "hsvi2";
  double precision = 1e-3;
  std::int64_t backups = 2'000;  // the work budget; past it the lab's lower bounds gain < 0.2%
  bool closed_policy = true;     // acting by the policy earns its lower bound (core/pomdp/hsvi.hpp)
  // SolverOptions::merged_observation_mass. A learned object model's every program reads a little
  // noisy, so each action has 2^k observations, nearly all of them nearly impossible: merging the
  // least likely 0.1% solves the two-box tasks 3.5-4x sooner at the same accuracy and success
  // (docs/architecture.md, "Solving the lab's POMDPs").
  double merged_observation_mass = 1e-3;
  // What identifies a solve's result (a cached policy is reused only for the same settings).
  nlohmann::json key() const {
    return {{"algorithm", algorithm},
            {"precision", precision},
            {"backups", backups},
            {"closed", closed_policy},
            {"merged_observation_mass", merged_observation_mass}};
  }
};

struct PolicySolve {
  std::shared_ptr<const pomdp::Policy> policy;
  pomdp::SolveStatus status = pomdp::SolveStatus::BudgetSpent;
  pomdp::SolverProgress final;
  // The result the settings define: converged or the budget spent, not cut short by cancel or deadline.
  bool complete() const { return status == pomdp::SolveStatus::Converged || status == pomdp::SolveStatus::BudgetSpent; }
};

// `stop` may carry a cancel token and a deadline; its work budget is replaced by the settings'.
PolicySolve solve_task_policy(const ObjectPomdp& task, const PolicySolveSettings& settings = {},
                              const Termination& stop = {},
                              std::function<void(const pomdp::SolverProgress&)> progress = {});

}  // namespace aspectlab
