#include "core/plan/atg_planner.hpp"

#include <algorithm>
#include <cmath>

namespace aspectlab {
namespace {

// Below this a value says no aspect within reach affords the goal.
constexpr double kNoPlan = 1e-3;

std::size_t most_probable_successor(const ObjectModel& m, std::size_t object, std::size_t action, std::size_t x) {
  std::size_t best = x;
  double p = -1;
  for (const Successor& s : m.successors(object, action, x))
    if (s.p > p) {
      p = s.p;
      best = s.aspect;
    }
  return best;
}

// The best action from x other than the goal (lowest index on a tie), and its value.
std::pair<std::size_t, double> best_action(const AtgValues& v, std::size_t x) {
  std::size_t best = v.goal;
  double q = -1;
  for (std::size_t a = 0; a < v.action[x].size(); ++a)
    if (a != v.goal && v.action[x][a] > q) {
      q = v.action[x][a];
      best = a;
    }
  return {best, q};
}

}  // namespace

double affordance(const ObjectModel& m, std::size_t object, std::size_t program, std::size_t x) {
  double plus = 0;
  for (const Successor& s : m.successors(object, program, x)) plus += s.p * m.aspects[s.aspect].p_plus[program];
  return plus;
}

AtgValues atg_values(const ObjectModel& m, std::size_t object, std::size_t goal, double discount) {
  const std::size_t X = m.num_aspects(), A = m.num_actions();
  AtgValues v;
  v.goal = goal;
  v.discount = discount;
  for (std::size_t x = 0; x < X; ++x) v.affordance.push_back(affordance(m, object, goal, x));
  v.value = v.affordance;
  v.action.assign(X, std::vector<double>(A, 0.0));
  for (int it = 0; it < 10'000; ++it) {
    double moved = 0;
    for (std::size_t x = 0; x < X; ++x)
      for (std::size_t a = 0; a < A; ++a) {
        if (a == goal) continue;
        double q = 0;
        for (const Successor& s : m.successors(object, a, x)) q += s.p * v.value[s.aspect];
        v.action[x][a] = discount * q;
      }
    for (std::size_t x = 0; x < X; ++x) {
      const double next = std::max(v.affordance[x], best_action(v, x).second);
      moved = std::max(moved, std::abs(next - v.value[x]));
      v.value[x] = next;
    }
    if (moved < 1e-9) break;
  }
  return v;
}

std::optional<AtgPlan> atg_plan(const ObjectModel& m, const AtgValues& v, std::size_t object, std::size_t from) {
  if (v.value[from] < kNoPlan) return std::nullopt;
  AtgPlan plan;
  plan.value = v.value[from];
  std::size_t x = from;
  for (std::size_t step = 0; step <= m.num_aspects(); ++step) {  // a most probable path visits an aspect once
    const auto [a, q] = best_action(v, x);
    if (v.affordance[x] >= q) break;
    plan.actions.push_back(a);
    x = most_probable_successor(m, object, a, x);
    plan.aspects.push_back(x);
  }
  plan.actions.push_back(v.goal);
  return plan;
}

AtgPlanner::AtgPlanner(const ObjectModel& m, std::size_t goal_program, std::size_t object)
    : m_(m), goal_(goal_program), object_(object), values_(atg_values(m, object, goal_program)) {}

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
  const Eigen::VectorXd aspects = b.aspects();
  Eigen::Index most = 0;
  aspects.maxCoeff(&most);
  const std::size_t at = std::size_t(most);
  if (expected_ && *expected_ != at) ++replans_;  // the edge failed: the world is elsewhere
  expected_.reset();
  d.scores.assign(m_.num_actions(), 0.0);
  double worth = 0;
  for (std::size_t x = 0; x < m_.num_aspects(); ++x) {
    const double p = aspects(Eigen::Index(x));
    if (p == 0) continue;
    worth += p * values_.value[x];
    d.scores[goal_] += p * values_.affordance[x];
    for (std::size_t a = 0; a < m_.num_actions(); ++a)
      if (a != goal_) d.scores[a] += p * values_.action[x][a];
  }
  if (worth < kNoPlan) {
    d.done = true;  // no aspect within reach affords the goal
    return d;
  }
  std::size_t best = goal_;
  for (std::size_t a = 0; a < m_.num_actions(); ++a)
    if (a != goal_ && d.scores[a] > d.scores[best]) best = a;
  d.action = best;
  if (best == goal_)
    goal_ran_ = true;
  else
    expected_ = most_probable_successor(m_, object_, best, at);
  believed_.push_back(m_.aspects[at].name);
  return d;
}

}  // namespace aspectlab
