// A control-basis controller c(φ, σ, τ) (Definition 1, Sec. 2.3): potential φ, feedback entity σ
// and motor resources τ. Each step gives the error Jacobian J = ∂e/∂u_τ (Eq. 2.1, for φ = ½|e|²)
// and the motor references Δu_τ = κ J# Δφ (Eq. 2.2), here Δu = -κ J# e, the step that descends φ.
// subject_to() composes controllers by priority in each other's null space (Eq. 2.3, n-fold).
#pragma once
#include <Eigen/Dense>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/control/potential.hpp"

namespace aspectlab::control {

// σ as a sensor publishes it: its value and how it moves with every motor of the robot.
struct Feedback {
  Eigen::VectorXd value;
  Eigen::MatrixXd jacobian;  // ∂σ/∂u, one column per motor of the whole robot
};

// One controller's contribution this step, over all motors (zero outside τ).
struct ControlTerm {
  double phi = 0;
  Eigen::MatrixXd J;               // ∂e/∂u (Eq. 2.1)
  Eigen::MatrixXd null_projector;  // I - J⁺J (Eq. 2.3)
  Eigen::VectorXd du;              // Eq. 2.2
};

class Controller {
 public:
  Controller(std::shared_ptr<const Potential> phi, std::string sigma, std::vector<int> tau, double gain);

  // nullopt when σ is absent: the reference is undefined and the controller is in state '-'.
  std::optional<ControlTerm> evaluate(const std::optional<Feedback>& sigma) const;

  const std::string& sigma() const { return sigma_; }
  const std::vector<int>& tau() const { return tau_; }
  const Potential& potential() const { return *phi_; }
  std::string name() const { return phi_->name() + "[" + sigma_ + "]"; }

 private:
  std::shared_ptr<const Potential> phi_;
  std::string sigma_;
  std::vector<int> tau_;
  double gain_;
};

// c_n ◁ ... ◁ c_2 ◁ c_1 with terms[0] = c_1 the superior: Δu = Δu_1 + N_1 (Δu_2 + N_2 (Δu_3 + ...)),
// N_i = I - J_i# J_i (Eq. 2.3 applied recursively), so no subordinate term moves a superior's φ.
Eigen::VectorXd subject_to(const std::vector<ControlTerm>& terms_by_priority);

}  // namespace aspectlab::control
