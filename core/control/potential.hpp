// Artificial potential functions φ ∈ Φ (Sec. 2.3): each is a quadratic navigation function
// φ(σ) = ½ |e(σ)|² of a residual e of the feedback σ, with a unique minimum at the reference.
// A potential gives e and ∂e/∂σ; the controller chains ∂σ/∂u to form the error Jacobian (Eq. 2.1).
#pragma once
#include <Eigen/Dense>
#include <memory>
#include <string>

namespace aspectlab::control {

struct Residual {
  Eigen::VectorXd e;          // φ = ½ eᵀe
  Eigen::MatrixXd de_dsigma;  // ∂e/∂σ
  double phi() const { return 0.5 * e.squaredNorm(); }
};

class Potential {
 public:
  virtual ~Potential() = default;
  virtual Residual residual(const Eigen::VectorXd& sigma) const = 0;
  virtual std::string name() const = 0;
};

// ½ |x - x_ref|² over a Cartesian position (σ = x ∈ R³, or any point the reference names).
std::unique_ptr<Potential> cartesian_position(Eigen::Vector3d reference);
// ½ |q - q_ref|² over a configuration (σ = joint angles).
std::unique_ptr<Potential> configuration(Eigen::VectorXd reference);
// ½ |(c - c_ref) / scale|² over an image-plane centroid in pixels (σ = (u, v)).
std::unique_ptr<Potential> image_centroid(Eigen::Vector2d reference_px, double scale_px);
// ½ ((f - f_ref) / scale)² over a contact normal force (σ = f, newtons).
std::unique_ptr<Potential> contact_force(double reference_n, double scale_n);
// Σ ½ (2 (q_i - mid_i) / range_i)²: rises toward each joint's limits, zero at mid-range; run in
// the null space of a task so the task never pays for it (Sec. 2.3.1).
std::unique_ptr<Potential> joint_limits(Eigen::VectorXd lower, Eigen::VectorXd upper);

}  // namespace aspectlab::control
