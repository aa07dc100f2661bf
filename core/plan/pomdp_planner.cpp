#include "core/plan/pomdp_planner.hpp"

#include <limits>

#include "core/pomdp/belief_cache.hpp"

namespace aspectlab {

PomdpPlanner::PomdpPlanner(std::shared_ptr<const ObjectPomdp> task, std::shared_ptr<const pomdp::Policy> policy)
    : task_(std::move(task)), policy_(std::move(policy)), updater_(task_->pomdp()) {}

bool PomdpPlanner::decides_recognition() const {
  for (int a = 0; a < task_->pomdp().num_actions; ++a)
    if (task_->recognized_by(a)) return true;
  return false;
}

Decision PomdpPlanner::select(const Belief& b, Rng&) {
  const pomdp::SparseVector sb = task_->belief(b);
  const std::uint64_t key = pomdp::belief_hash(sb);
  std::vector<Remembered>& same_key = remembered_[key];
  for (const Remembered& r : same_key)
    if (r.belief.index == sb.index && r.belief.value == sb.value) return r.decision;
  Decision d = decide(sb);
  if (++remembered_count_ > kMaxRemembered) {
    remembered_.clear();
    remembered_count_ = 1;
  }
  remembered_[key].push_back({sb, d});
  return d;
}

Decision PomdpPlanner::decide(const pomdp::SparseVector& sb) {
  const pomdp::Pomdp& m = task_->pomdp();
  Decision d;
  int best = 0;
  double best_q = -std::numeric_limits<double>::infinity();
  for (int a = 0; a < m.num_actions; ++a) {
    double q = updater_.reward(sb, a);
    for (const pomdp::Successor& s : updater_.successors(sb, a))
      q += m.discount * s.probability * policy_->value(s.belief);
    if (auto program = task_->program_of(a)) {
      if (d.scores.size() <= *program) d.scores.resize(*program + 1);
      d.scores[*program] = q;
    } else {
      d.extra_scores.emplace_back(m.action_names[std::size_t(a)], q);
    }
    if (q > best_q) {
      best_q = q;
      best = a;
    }
  }
  if (auto object = task_->recognized_by(best))
    d.recognize = object;
  else
    d.action = *task_->program_of(best);
  return d;
}

}  // namespace aspectlab
