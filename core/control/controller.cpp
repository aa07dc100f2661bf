#include "core/control/controller.hpp"

#include <stdexcept>

#include "core/control/pseudo_inverse.hpp"

namespace aspectlab::control {

Controller::Controller(std::shared_ptr<const Potential> phi, std::string sigma, std::vector<int> tau, double gain)
    : phi_(std::move(phi)), sigma_(std::move(sigma)), tau_(std::move(tau)), gain_(gain) {
  if (!phi_) throw std::invalid_argument("controller needs a potential");
  if (gain_ <= 0) throw std::invalid_argument("controller gain κ must be positive");
}

std::optional<ControlTerm> Controller::evaluate(const std::optional<Feedback>& sigma) const {
  if (!sigma) return std::nullopt;
  const Residual r = phi_->residual(sigma->value);
  const Eigen::Index motors = sigma->jacobian.cols();
  // Only the motors in τ are this controller's to move.
  Eigen::MatrixXd de_du = Eigen::MatrixXd::Zero(r.e.size(), motors);
  const Eigen::MatrixXd full = r.de_dsigma * sigma->jacobian;
  for (const int m : tau_) {
    if (m < 0 || m >= motors) throw std::out_of_range(name() + ": motor " + std::to_string(m) + " is not on the robot");
    de_du.col(m) = full.col(m);
  }
  ControlTerm t;
  t.phi = r.phi();
  t.J = std::move(de_du);
  PseudoInverse inverse = pseudo_inverse(t.J);
  t.du = -gain_ * inverse.damped * r.e;
  t.null_projector = std::move(inverse.null_projector);
  return t;
}

Eigen::VectorXd subject_to(const std::vector<ControlTerm>& terms) {
  if (terms.empty()) return {};
  Eigen::VectorXd du = terms.back().du;
  for (auto it = terms.rbegin() + 1; it != terms.rend(); ++it) du = it->du + it->null_projector * du;
  return du;
}

}  // namespace aspectlab::control
