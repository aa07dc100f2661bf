// A PolicyProvider backed by the store: a POMDP task's policy is solved once per (model
// version, task, solver settings) and reused by every later trial, in the server and the CLI.
// A solve cut short (cancelled, or past a deadline) is used by the trial that asked for it but
// never stored, so the cache only holds what the settings define.
#pragma once
#include <cstdint>

#include "core/plan/planner_registry.hpp"
#include "core/plan/policy_solve.hpp"
#include "db/store.hpp"

namespace aspectlab::app {

// `stop` carries the caller's cancel token (a task's); `progress` sees the solver's bounds while
// a policy is being solved (not when it is cached).
PolicyProvider stored_policies(db::Store& store, std::int64_t model_id, PolicySolveSettings settings = {},
                               Termination stop = {}, std::function<void(const pomdp::SolverProgress&)> progress = {});

}  // namespace aspectlab::app
