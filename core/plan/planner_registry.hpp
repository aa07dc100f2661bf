// Planners and belief filters by the names used everywhere (REST, CLI, store): one place
// that knows which exist, so an unknown name is refused the same way on every surface.
#pragma once
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "core/belief/belief_filter.hpp"
#include "core/plan/mi_planner.hpp"
#include "core/plan/planner.hpp"

namespace aspectlab {

struct NamedEntry {
  std::string name;
  std::string description;
};

const std::vector<NamedEntry>& planner_names();
const std::vector<NamedEntry>& filter_names();

class ObjectPomdp;
namespace pomdp {
class Policy;
}

// How a planner that needs a solved policy gets one: by default it is solved here with the
// lab's settings (core/plan/policy_solve.hpp); the server and the CLI pass one that caches
// policies in the store.
using PolicyProvider = std::function<std::shared_ptr<const pomdp::Policy>(const ObjectModel&, const ObjectPomdp&)>;
std::shared_ptr<const pomdp::Policy> solve_policy(const ObjectPomdp& task);

// The lookahead of the lab's "mi" and "mi-state" planners (core/plan/mi_planner.hpp).
MiLookahead lab_mi_lookahead();

// Return nullptr for an unknown name; the caller says where the name came from.
std::unique_ptr<Planner> make_planner(const std::string& name, const ObjectModel& m,
                                      const PolicyProvider& policies = {});
bool is_planner(const std::string& name);
std::unique_ptr<BeliefFilter> make_filter(const std::string& name, const ObjectModel& m);

}  // namespace aspectlab
