// The pseudo-inverse J# of Eq. 2.2, computed robustly, and the null-space projector of Eq. 2.3,
// both from one SVD. Singular values near zero are damped in J# (damped least squares), so a
// controller near a singular configuration asks for small motions instead of huge ones; the
// projector I - J⁺J uses the rank-truncated inverse, so it is exact: J (I - J⁺J) = 0.
#pragma once
#include <Eigen/Dense>

namespace aspectlab::control {

struct PseudoInverse {
  Eigen::MatrixXd damped;          // J#, for the controller's own step
  Eigen::MatrixXd null_projector;  // I - J⁺J, for subordinate controllers
};

// Each singular value s below `singular_threshold` is inverted as s / (s² + λ²) with λ² rising
// smoothly to `max_damping`² as s falls to 0; values below 1e-9 of the largest count as rank loss.
PseudoInverse pseudo_inverse(const Eigen::MatrixXd& J, double singular_threshold = 1e-2, double max_damping = 1e-2);

inline Eigen::MatrixXd damped_pseudo_inverse(const Eigen::MatrixXd& J) { return pseudo_inverse(J).damped; }

}  // namespace aspectlab::control
