#include "core/plan/mi_planner.hpp"

#include <algorithm>
#include <limits>
#include <stdexcept>

#include "core/belief/bayes_filter.hpp"

namespace aspectlab {

MiPlanner::MiPlanner(const ObjectModel& model, InformationTarget target, std::vector<bool> allowed, int max_lookahead,
                     int horizon)
    : model_(model),
      target_(target),
      allowed_(std::move(allowed)),
      max_lookahead_(std::max(1, max_lookahead)),
      horizon_(std::clamp(horizon, 1, max_lookahead_)) {
  if (allowed_.empty()) allowed_.assign(model.num_actions(), true);
  if (allowed_.size() != model.num_actions() || std::find(allowed_.begin(), allowed_.end(), true) == allowed_.end())
    throw std::invalid_argument("MiPlanner: the action mask must name at least one of the model's actions");
  tables_.reserve(model.num_actions());
  for (std::size_t a = 0; a < model.num_actions(); ++a) tables_.emplace_back(model, a);
  // Actions that read the same programs and move every object alike (the visual programs, run as
  // actions) have the same value at every belief: each is computed once, for the first of them.
  alike_.resize(model.num_actions());
  for (std::size_t a = 0; a < model.num_actions(); ++a) {
    alike_[a] = a;
    for (std::size_t r = 0; r < a; ++r) {
      bool same = alike_[r] == r && model.observed_programs(r) == model.observed_programs(a);
      for (std::size_t o = 0; same && o < model.num_objects(); ++o)
        same = model.objects[o].transition[r] == model.objects[o].transition[a];
      if (same) {
        alike_[a] = r;
        break;
      }
    }
  }
}

std::string MiPlanner::name() const {
  if (max_lookahead_ == 1) return "mi-greedy";
  return target_ == InformationTarget::State ? "mi-state" : "mi";
}

std::vector<double> MiPlanner::scores(const Belief& b) const {
  std::vector<double> s(model_.num_actions());
  for (std::size_t a = 0; a < s.size(); ++a) s[a] = mutual_information(tables_[a], predict(model_, b, a), target_);
  return s;
}

namespace {
constexpr double kTie = 1e-12;      // bits: scores closer than this are equal
constexpr double kUnlikely = 1e-6;  // outcomes less likely than this are left out of V_d
}  // namespace

double MiPlanner::value(const Belief& b, std::size_t a, int depth) const {
  const Belief predicted = predict(model_, b, a);
  double v = mutual_information(tables_[a], predicted, target_);
  if (depth <= 1) return v;
  const Eigen::MatrixXd& lik = tables_[a].likelihood();  // outcomes × aspects
  std::vector<double> done(model_.num_actions());        // V_{d-1} by the first of each alike group
  for (Eigen::Index z = 0; z < lik.rows(); ++z) {
    // b^{a,z}(o, x) ∝ b̄(o, x) Pr(z | x, a) (Eq. 4.2), and Pr(z | a) its normaliser (Eq. 4.7).
    Eigen::MatrixXd post = predicted.p().array().rowwise() * lik.row(z).array();
    const double pz = post.sum();
    if (pz < kUnlikely) continue;
    post /= pz;
    const Belief next(std::move(post));
    double best = 0;
    std::fill(done.begin(), done.end(), -1.0);
    for (std::size_t a2 = 0; a2 < model_.num_actions(); ++a2) {
      if (!allowed_[a2]) continue;
      double& va = done[alike_[a2]];
      if (va < 0) va = value(next, alike_[a2], depth - 1);
      best = std::max(best, va);
    }
    v += pz * best;
  }
  return v;
}

std::vector<double> MiPlanner::lookahead_scores(const Belief& b, int depth) const {
  std::vector<double> s(model_.num_actions());
  for (std::size_t a = 0; a < s.size(); ++a) s[a] = alike_[a] < a ? s[alike_[a]] : value(b, a, depth);
  return s;
}

Decision MiPlanner::select(const Belief& b, Rng& rng) {
  Decision d;
  last_depth_ = horizon_;
  d.scores = horizon_ == 1 ? scores(b) : lookahead_scores(b, horizon_);
  // Stalled: every allowed score zero, or all of them equal. Then look one action further.
  const auto stalled = [&](const std::vector<double>& s) {
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (std::size_t a = 0; a < s.size(); ++a)
      if (allowed_[a]) {
        lo = std::min(lo, s[a]);
        hi = std::max(hi, s[a]);
      }
    return hi <= kTie || hi - lo <= kTie;
  };
  while (last_depth_ < max_lookahead_ && stalled(d.scores)) d.scores = lookahead_scores(b, ++last_depth_);
  double best = -std::numeric_limits<double>::infinity();
  for (std::size_t a = 0; a < d.scores.size(); ++a)
    if (allowed_[a]) best = std::max(best, d.scores[a]);
  std::vector<std::size_t> ties;
  for (std::size_t a = 0; a < d.scores.size(); ++a)
    if (allowed_[a] && d.scores[a] >= best - kTie) ties.push_back(a);
  d.action = ties[std::uniform_int_distribution<std::size_t>(0, ties.size() - 1)(rng)];
  return d;
}

}  // namespace aspectlab
