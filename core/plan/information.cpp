#include "core/plan/information.hpp"

#include <cmath>
#include <stdexcept>

namespace aspectlab {

double entropy_bits(const Eigen::Ref<const Eigen::VectorXd>& p) {
  double h = 0;
  for (Eigen::Index i = 0; i < p.size(); ++i)
    if (p[i] > 0) h -= p[i] * std::log2(p[i]);
  return h;
}

OutcomeTable::OutcomeTable(const ObjectModel& m, std::size_t action) : programs_(m.observed_programs(action)) {
  const std::size_t k = programs_.size();
  if (k > kMaxObservedPrograms)
    throw std::invalid_argument("action '" + m.programs[action].name + "' observes " + std::to_string(k) +
                                " programs; exact mutual information supports at most " +
                                std::to_string(kMaxObservedPrograms));
  const std::size_t n = std::size_t{1} << k;
  lik_.resize(Eigen::Index(n), Eigen::Index(m.num_aspects()));
  for (std::size_t x = 0; x < m.num_aspects(); ++x) {
    // Built bit by bit: entry z extends entry z without its highest bit.
    lik_(0, x) = 1.0;
    for (std::size_t j = 0; j < k; ++j) {
      const double q = m.aspects[x].p_plus[programs_[j]];
      const std::size_t half = std::size_t{1} << j;
      for (std::size_t z = 0; z < half; ++z) {
        lik_(Eigen::Index(z | half), x) = lik_(Eigen::Index(z), x) * q;
        lik_(Eigen::Index(z), x) *= 1.0 - q;
      }
    }
  }
}

Observation OutcomeTable::outcome(std::size_t z) const {
  Observation o;
  for (std::size_t j = 0; j < programs_.size(); ++j)
    o.readings.push_back({programs_[j], (z >> j) & 1 ? Gamma::Plus : Gamma::Minus});
  return o;
}

double mutual_information(const OutcomeTable& table, const Belief& predicted, InformationTarget target) {
  const Eigen::MatrixXd& lik = table.likelihood();  // Z × X
  double mi = 0;
  // The products are small (2^k × aspects × objects): lazily evaluated, without the packing a
  // general matrix product spends on them, which took most of the planner's time.
  if (target == InformationTarget::State) {
    const Eigen::VectorXd px = predicted.aspects();
    const Eigen::VectorXd pz = lik.lazyProduct(px);  // Eq. 4.7
    // Pr(z | x', a) does not depend on o, so Σ_o collapses to the aspect marginal.
    for (Eigen::Index x = 0; x < lik.cols(); ++x) {
      if (px[x] <= 0) continue;
      for (Eigen::Index z = 0; z < lik.rows(); ++z) {
        const double l = lik(z, x);
        if (l > 0 && pz[z] > 0) mi += px[x] * l * std::log2(l / pz[z]);
      }
    }
  } else {
    const Eigen::MatrixXd joint = lik.lazyProduct(predicted.p().transpose());  // Z × O: Pr(z, o), Σ over x'
    const Eigen::VectorXd pz = joint.rowwise().sum();                          // Eq. 4.7
    const Eigen::VectorXd po = predicted.objects();
    for (Eigen::Index o = 0; o < joint.cols(); ++o) {
      if (po[o] <= 0) continue;
      for (Eigen::Index z = 0; z < joint.rows(); ++z) {
        const double pzo = joint(z, o);  // Pr(z, o)
        if (pzo > 0 && pz[z] > 0) mi += pzo * std::log2(pzo / (po[o] * pz[z]));
      }
    }
  }
  return std::max(0.0, mi);  // clamp rounding below zero
}

}  // namespace aspectlab
