// The controller state p ∈ {X, -, 0, 1} (Definition 2, Eq. 2.4) read from the dynamics of φ:
// X before the controller is evaluated, '-' once its reference is missing from the feedback
// (absorbing: φ has no gradient), '0' while |φ̇| > ε (transient), '1' once |φ̇| <= ε (converged).
// The program state γ (Eq. 3.1) is '+' exactly when p ∈ {0, 1}.
#pragma once
#include <optional>
#include <string_view>
#include <vector>

#include "core/model/program.hpp"

namespace aspectlab::control {

enum class ControllerState : char { Unknown = 'X', NoReference = '-', Transient = '0', Converged = '1' };

constexpr char to_char(ControllerState p) { return static_cast<char>(p); }
constexpr Gamma gamma_of(ControllerState p) {  // Eq. 3.1
  return p == ControllerState::Transient || p == ControllerState::Converged ? Gamma::Plus : Gamma::Minus;
}

// Follows one controller's φ over time. φ̇ is the change per second over the last `window`
// samples, so one noisy sample does not flip the state.
class StateClassifier {
 public:
  explicit StateClassifier(double epsilon, int window = 3) : epsilon_(epsilon), window_(window) {}

  // One sample: φ at time t (s), or nullopt when σ lacks the reference.
  ControllerState update(std::optional<double> phi, double t);
  ControllerState state() const { return state_; }

 private:
  double epsilon_;
  int window_;
  std::vector<std::pair<double, double>> samples_;  // (t, φ), the last `window` + 1
  ControllerState state_ = ControllerState::Unknown;
};

// Classifies a recorded trace: the state after its last sample.
ControllerState classify(const std::vector<std::optional<double>>& phi, double dt, double epsilon, int window = 3);

}  // namespace aspectlab::control
