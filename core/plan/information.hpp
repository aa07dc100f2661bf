// Information measures for action selection (Sec. 4.2), in bits:
//   H(x) = -Σ Pr(x) log Pr(x)                                                (Eq. 4.6)
//   Pr(z | a) = Σ_x' Pr(z | x', a) Pr(x')                                    (Eq. 4.7)
//   I(x'; z | a) = Σ_x' Σ_z Pr(x') Pr(z | x', a) log(Pr(z | x', a) / Pr(z | a))  (Eq. 4.9)
// The outcome table enumerates every joint value z of the programs read after action a.
#pragma once
#include <Eigen/Core>

#include "core/belief/belief.hpp"

namespace aspectlab {

double entropy_bits(const Eigen::Ref<const Eigen::VectorXd>& p);  // Eq. 4.6

// Pr(z | x', a) for all 2^k outcomes z of the k programs observed after action a.
class OutcomeTable {
 public:
  static constexpr std::size_t kMaxObservedPrograms = 20;
  OutcomeTable(const ObjectModel& m, std::size_t action);
  const Eigen::MatrixXd& likelihood() const { return lik_; }  // outcomes × aspects
  Observation outcome(std::size_t z) const;                   // bit j of z is program programs_[j]

 private:
  std::vector<std::size_t> programs_;
  Eigen::MatrixXd lik_;
};

// What the planner tries to learn about: the whole hidden state (o, x) as Eq. 4.8 writes
// it, or only the object's identity.
enum class InformationTarget { State, Object };

// Eq. 4.9 evaluated at the predicted belief b̄ (already pushed through the action).
double mutual_information(const OutcomeTable& table, const Belief& predicted, InformationTarget target);

}  // namespace aspectlab
