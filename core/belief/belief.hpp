// The belief bel(x) over the hidden state x = (object o, aspect x) of the DBN in Fig. 3.2,
// kept as a dense objects × aspects matrix of probabilities that sums to 1.
#pragma once
#include <Eigen/Core>

#include "core/model/object_model.hpp"

namespace aspectlab {

class Belief {
 public:
  Belief() = default;
  explicit Belief(Eigen::MatrixXd p) : p_(std::move(p)) {}

  // P(o, x) = P(o) P(x | o) with a uniform P(o).
  static Belief prior(const ObjectModel& m) {
    Eigen::MatrixXd p(m.num_objects(), m.num_aspects());
    for (std::size_t o = 0; o < m.num_objects(); ++o)
      for (std::size_t x = 0; x < m.num_aspects(); ++x) p(o, x) = m.objects[o].prior[x] / double(m.num_objects());
    return Belief(std::move(p));
  }

  const Eigen::MatrixXd& p() const { return p_; }
  Eigen::MatrixXd& p() { return p_; }
  double operator()(std::size_t o, std::size_t x) const { return p_(o, x); }

  Eigen::VectorXd objects() const { return p_.rowwise().sum(); }
  Eigen::VectorXd aspects() const { return p_.colwise().sum().transpose(); }

  // Most probable object and its probability.
  std::pair<std::size_t, double> best_object() const {
    Eigen::Index i = 0;
    double v = objects().maxCoeff(&i);
    return {std::size_t(i), v};
  }

 private:
  Eigen::MatrixXd p_;
};

}  // namespace aspectlab
