#include "core/belief/bayes_filter.hpp"

namespace aspectlab {

Belief predict(const ObjectModel& m, const Belief& b, std::size_t action) {
  Eigen::MatrixXd next = Eigen::MatrixXd::Zero(b.p().rows(), b.p().cols());
  for (std::size_t o = 0; o < m.num_objects(); ++o)
    for (std::size_t x = 0; x < m.num_aspects(); ++x) {
      const double w = b(o, x);
      if (w == 0.0) continue;
      for (const Successor& s : m.successors(o, action, x)) next(o, s.aspect) += s.p * w;
    }
  return Belief(std::move(next));
}

bool correct(const ObjectModel& m, Belief& b, const Observation& z) {
  Eigen::MatrixXd post = b.p();
  for (std::size_t x = 0; x < m.num_aspects(); ++x) post.col(x) *= m.aspects[x].likelihood(z);
  const double total = post.sum();
  if (!(total > 0.0)) return false;
  b.p() = post / total;  // η = 1 / total
  return true;
}

}  // namespace aspectlab
