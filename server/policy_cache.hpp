// A PolicyProvider backed by the store: a POMDP task's policy is solved once per (model
// version, task, solver settings) and reused by every later trial, in the server and the CLI.
#pragma once
#include <cstdint>

#include "core/plan/planner_registry.hpp"
#include "core/pomdp/hsvi.hpp"
#include "db/store.hpp"

namespace aspectlab::server {

inline constexpr double kPolicySolveSeconds = 10.0;

// `progress` sees the solver's bounds while a policy is being solved (not when it is cached).
PolicyProvider stored_policies(db::Store& store, std::int64_t model_id, double solve_seconds = kPolicySolveSeconds,
                               std::function<void(const pomdp::SolverProgress&)> progress = {});

}  // namespace aspectlab::server
