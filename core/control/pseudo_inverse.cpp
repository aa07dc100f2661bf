#include "core/control/pseudo_inverse.hpp"

namespace aspectlab::control {

PseudoInverse pseudo_inverse(const Eigen::MatrixXd& J, double singular_threshold, double max_damping) {
  const Eigen::Index n = J.cols();
  PseudoInverse out{Eigen::MatrixXd::Zero(n, J.rows()), Eigen::MatrixXd::Identity(n, n)};
  if (J.size() == 0) return out;
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(J, Eigen::ComputeThinU | Eigen::ComputeThinV);  // rank <= min(m, n)
  const Eigen::VectorXd& s = svd.singularValues();
  const double rank_tolerance = 1e-9 * (s.size() ? s(0) : 0.0);
  const Eigen::MatrixXd& U = svd.matrixU();
  const Eigen::MatrixXd& V = svd.matrixV();
  for (Eigen::Index i = 0; i < s.size(); ++i) {
    if (s(i) <= rank_tolerance) break;  // sorted descending
    double lambda2 = 0;
    if (s(i) < singular_threshold) {
      const double r = s(i) / singular_threshold;
      lambda2 = (1 - r * r) * max_damping * max_damping;
    }
    out.damped += (s(i) / (s(i) * s(i) + lambda2)) * V.col(i) * U.col(i).transpose();
    out.null_projector -= V.col(i) * V.col(i).transpose();
  }
  return out;
}

}  // namespace aspectlab::control
