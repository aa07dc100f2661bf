#include "core/plan/mi_planner.hpp"

#include <algorithm>
#include <limits>
#include <numeric>
#include <stdexcept>

#include "core/belief/bayes_filter.hpp"

namespace aspectlab {

MiPlanner::MiPlanner(const ObjectModel& model, InformationTarget target, std::vector<bool> allowed,
                     MiLookahead lookahead)
    : model_(model), target_(target), allowed_(std::move(allowed)), lookahead_(lookahead) {
  lookahead_.max_depth = std::max(1, lookahead_.max_depth);
  lookahead_.horizon = std::clamp(lookahead_.horizon, 1, lookahead_.max_depth);
  if (!(lookahead_.discount > 0 && lookahead_.discount <= 1) ||
      !(lookahead_.dropped_share >= 0 && lookahead_.dropped_share < 1))
    throw std::invalid_argument("MiPlanner: the discount must lie in (0, 1] and the dropped share in [0, 1)");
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
  if (lookahead_.max_depth == 1) return "mi-greedy";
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
  // Pr(z | a) for every outcome (Eq. 4.7); the likeliest are followed until all but
  // `dropped_share` of the mass is, and the rest left out of the sum.
  const Eigen::VectorXd pz_all = lik * predicted.p().colwise().sum().transpose();
  std::vector<Eigen::Index> order(static_cast<std::size_t>(lik.rows()));
  std::iota(order.begin(), order.end(), Eigen::Index{0});
  std::sort(order.begin(), order.end(), [&](Eigen::Index l, Eigen::Index r) { return pz_all[l] > pz_all[r]; });
  std::vector<double> done(model_.num_actions());  // V_{d-1} by the first of each alike group
  double followed = 0;
  for (Eigen::Index z : order) {
    const double pz = pz_all[z];
    if (pz < kUnlikely || followed >= 1 - lookahead_.dropped_share) break;
    followed += pz;
    // b^{a,z}(o, x) ∝ b̄(o, x) Pr(z | x, a) (Eq. 4.2), and Pr(z | a) its normaliser.
    Eigen::MatrixXd post = predicted.p().array().rowwise() * lik.row(z).array();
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
    v += lookahead_.discount * pz * best;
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
  last_depth_ = lookahead_.horizon;
  d.scores = last_depth_ == 1 ? scores(b) : lookahead_scores(b, last_depth_);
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
  while (last_depth_ < lookahead_.max_depth && stalled(d.scores)) d.scores = lookahead_scores(b, ++last_depth_);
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
