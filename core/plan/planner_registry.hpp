// Planners and belief filters by the names used everywhere (REST, CLI, store): one place
// that knows which exist, so an unknown name is refused the same way on every surface.
#pragma once
#include <memory>
#include <string>
#include <vector>

#include "core/belief/belief_filter.hpp"
#include "core/plan/planner.hpp"

namespace aspectlab {

struct NamedEntry {
  std::string name;
  std::string description;
};

const std::vector<NamedEntry>& planner_names();
const std::vector<NamedEntry>& filter_names();

// Return nullptr for an unknown name; the caller says where the name came from.
std::unique_ptr<Planner> make_planner(const std::string& name, const ObjectModel& m);
std::unique_ptr<BeliefFilter> make_filter(const std::string& name, const ObjectModel& m);

}  // namespace aspectlab
