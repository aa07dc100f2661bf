#include "core/plan/atg_planner.hpp"

#include <cmath>
#include <limits>
#include <map>
#include <queue>

namespace aspectlab {

std::optional<AtgPlan> most_probable_path(const Atg& g, std::size_t from,
                                          const std::function<bool(std::size_t)>& goal) {
  if (goal(from)) return AtgPlan{};
  std::map<std::size_t, double> cost{{from, 0.0}};
  std::map<std::size_t, const AtgEdge*> via;
  using Item = std::pair<double, std::size_t>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
  open.push({0.0, from});
  while (!open.empty()) {
    const auto [c, x] = open.top();
    open.pop();
    if (c > cost[x]) continue;
    if (goal(x)) {
      AtgPlan plan;
      plan.probability = std::exp(-c);
      for (std::size_t y = x; y != from; y = via[y]->from) {
        plan.actions.insert(plan.actions.begin(), via[y]->action);
        plan.aspects.insert(plan.aspects.begin(), y);
      }
      return plan;
    }
    for (const AtgEdge& e : g.edges) {
      if (e.from != x || e.p <= 0) continue;
      const double next = c - std::log(e.p);
      const auto it = cost.find(e.to);
      if (it == cost.end() || next < it->second) {
        cost[e.to] = next;
        via[e.to] = &e;
        open.push({next, e.to});
      }
    }
  }
  return std::nullopt;
}

AtgPlanner::AtgPlanner(const ObjectModel& m, std::size_t goal_program, std::size_t object)
    : m_(m), goal_(goal_program), object_(object), atg_(build_atg(m, object)) {}

double affordance(const ObjectModel& m, std::size_t object, std::size_t program, std::size_t x) {
  double plus = 0;
  for (const Successor& s : m.successors(object, program, x)) plus += s.p * m.aspects[s.aspect].p_plus[program];
  return plus;
}

bool AtgPlanner::affords(std::size_t x) const { return affordance(m_, object_, goal_, x) >= 0.5; }

void AtgPlanner::begin_episode() {
  expected_.reset();
  goal_ran_ = false;
  replans_ = 0;
  believed_.clear();
}

Decision AtgPlanner::select(const Belief& b, Rng&) {
  Decision d;
  if (goal_ran_) {  // the goal program ran: what it read is the outcome
    d.done = true;
    return d;
  }
  Eigen::Index most = 0;
  b.aspects().maxCoeff(&most);
  const std::size_t at = std::size_t(most);
  if (expected_ && *expected_ != at) ++replans_;  // the edge failed: plan again from where the world is
  expected_.reset();
  const auto goal = [this](std::size_t x) { return affords(x); };
  d.scores.assign(m_.num_actions(), 0.0);
  for (const AtgEdge& e : atg_.edges)
    if (e.from == at)
      if (const auto rest = most_probable_path(atg_, e.to, goal))
        d.scores[e.action] = std::max(d.scores[e.action], e.p * rest->probability);
  if (affords(at)) {
    d.action = goal_;
    d.scores[goal_] = 1.0;
    goal_ran_ = true;
  } else if (const auto plan = most_probable_path(atg_, at, goal); plan && !plan->actions.empty()) {
    d.action = plan->actions.front();
    expected_ = plan->aspects.front();
  } else {
    d.done = true;  // no path to an aspect that affords the goal
    return d;
  }
  believed_.push_back(m_.aspects[at].name);
  return d;
}

}  // namespace aspectlab
