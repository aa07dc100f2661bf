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

AtgRun run_atg_plan(const Atg& g, std::size_t start, const std::function<bool(std::size_t)>& goal,
                    const std::function<std::size_t(std::size_t)>& act, int max_actions) {
  AtgRun run;
  std::size_t at = start;
  bool first = true;
  while (int(run.executed.size()) < max_actions) {
    if (goal(at)) {
      run.reached = true;
      return run;
    }
    const auto plan = most_probable_path(g, at, goal);
    if (!plan || plan->actions.empty()) return run;
    if (!first) ++run.replans;
    first = false;
    for (std::size_t k = 0; k < plan->actions.size() && int(run.executed.size()) < max_actions; ++k) {
      run.executed.push_back(plan->actions[k]);
      at = act(plan->actions[k]);
      if (at != plan->aspects[k]) break;  // the edge failed: replan from where the world is
    }
  }
  run.reached = goal(at);
  return run;
}

}  // namespace aspectlab
