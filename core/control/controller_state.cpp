#include "core/control/controller_state.hpp"

#include <cmath>

namespace aspectlab::control {

ControllerState StateClassifier::update(std::optional<double> phi, double t) {
  if (state_ == ControllerState::NoReference) return state_;  // absorbing
  if (!phi) return state_ = ControllerState::NoReference;
  samples_.emplace_back(t, *phi);
  if (samples_.size() > static_cast<std::size_t>(window_) + 1) samples_.erase(samples_.begin());
  if (samples_.size() < 2) return state_ = ControllerState::Transient;  // no rate yet: still moving
  const auto& [t0, phi0] = samples_.front();
  const auto& [t1, phi1] = samples_.back();
  const double rate = t1 > t0 ? std::abs(phi1 - phi0) / (t1 - t0) : 0.0;
  return state_ = rate > epsilon_ ? ControllerState::Transient : ControllerState::Converged;
}

ControllerState classify(const std::vector<std::optional<double>>& phi, double dt, double epsilon, int window) {
  StateClassifier c(epsilon, window);
  for (std::size_t i = 0; i < phi.size(); ++i) c.update(phi[i], static_cast<double>(i) * dt);
  return c.state();
}

}  // namespace aspectlab::control
