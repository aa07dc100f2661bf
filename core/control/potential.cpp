#include "core/control/potential.hpp"

#include <stdexcept>

namespace aspectlab::control {
namespace {

// e = W (σ - σ_ref) with a diagonal weight W: the shape every potential here shares.
class WeightedQuadratic final : public Potential {
 public:
  WeightedQuadratic(std::string name, Eigen::VectorXd reference, Eigen::VectorXd weight)
      : name_(std::move(name)), reference_(std::move(reference)), weight_(std::move(weight)) {}

  Residual residual(const Eigen::VectorXd& sigma) const override {
    if (sigma.size() != reference_.size())
      throw std::invalid_argument(name_ + ": feedback has " + std::to_string(sigma.size()) + " values, reference " +
                                  std::to_string(reference_.size()));
    return {weight_.cwiseProduct(sigma - reference_), weight_.asDiagonal()};
  }
  std::string name() const override { return name_; }

 private:
  std::string name_;
  Eigen::VectorXd reference_;
  Eigen::VectorXd weight_;
};

}  // namespace

std::unique_ptr<Potential> cartesian_position(Eigen::Vector3d reference) {
  return std::make_unique<WeightedQuadratic>("cartesian_position", reference, Eigen::Vector3d::Ones());
}

std::unique_ptr<Potential> configuration(Eigen::VectorXd reference) {
  const auto n = reference.size();
  return std::make_unique<WeightedQuadratic>("configuration", std::move(reference), Eigen::VectorXd::Ones(n));
}

std::unique_ptr<Potential> image_centroid(Eigen::Vector2d reference_px, double scale_px) {
  return std::make_unique<WeightedQuadratic>("image_centroid", reference_px, Eigen::Vector2d::Constant(1.0 / scale_px));
}

std::unique_ptr<Potential> contact_force(double reference_n, double scale_n) {
  return std::make_unique<WeightedQuadratic>("contact_force", Eigen::VectorXd::Constant(1, reference_n),
                                             Eigen::VectorXd::Constant(1, 1.0 / scale_n));
}

std::unique_ptr<Potential> joint_limits(Eigen::VectorXd lower, Eigen::VectorXd upper) {
  if (lower.size() != upper.size() || ((upper - lower).array() <= 0).any())
    throw std::invalid_argument("joint_limits: each upper limit must exceed its lower limit");
  const Eigen::VectorXd mid = 0.5 * (lower + upper);
  const Eigen::VectorXd weight = 2.0 * (upper - lower).cwiseInverse();
  return std::make_unique<WeightedQuadratic>("joint_limits", mid, weight);
}

}  // namespace aspectlab::control
