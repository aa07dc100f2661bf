#include "core/plan/mi_planner.hpp"

#include <algorithm>
#include <limits>
#include <stdexcept>

#include "core/belief/bayes_filter.hpp"

namespace aspectlab {

MiPlanner::MiPlanner(const ObjectModel& model, InformationTarget target, std::vector<bool> allowed)
    : model_(model), target_(target), allowed_(std::move(allowed)) {
  if (allowed_.empty()) allowed_.assign(model.num_actions(), true);
  if (allowed_.size() != model.num_actions() || std::find(allowed_.begin(), allowed_.end(), true) == allowed_.end())
    throw std::invalid_argument("MiPlanner: the action mask must name at least one of the model's actions");
  tables_.reserve(model.num_actions());
  for (std::size_t a = 0; a < model.num_actions(); ++a) tables_.emplace_back(model, a);
}

std::vector<double> MiPlanner::scores(const Belief& b) const {
  std::vector<double> s(model_.num_actions());
  for (std::size_t a = 0; a < s.size(); ++a) s[a] = mutual_information(tables_[a], predict(model_, b, a), target_);
  return s;
}

Decision MiPlanner::select(const Belief& b, Rng& rng) {
  Decision d;
  d.scores = scores(b);
  double best = -std::numeric_limits<double>::infinity();
  for (std::size_t a = 0; a < d.scores.size(); ++a)
    if (allowed_[a]) best = std::max(best, d.scores[a]);
  std::vector<std::size_t> ties;
  for (std::size_t a = 0; a < d.scores.size(); ++a)
    if (allowed_[a] && d.scores[a] >= best - 1e-12) ties.push_back(a);
  d.action = ties[std::uniform_int_distribution<std::size_t>(0, ties.size() - 1)(rng)];
  return d;
}

}  // namespace aspectlab
