// An aspect (Sec. 3.1.1): a reliable pattern of simultaneously observable program states,
// modelled as one Bernoulli variable per program, p(γ_j = + | x). Under the naive-Bayes
// assumption the likelihood of an observation is the product over its readings (Eq. 3.3).
#pragma once
#include <string>
#include <vector>

#include "core/model/observation.hpp"

namespace aspectlab {

struct Aspect {
  std::string name;
  std::vector<double> p_plus;  // indexed by program

  double p(const Reading& r) const {
    const double q = p_plus[r.program];
    return r.gamma == Gamma::Plus ? q : 1.0 - q;
  }

  // p(z | x) = Π_j p(γ_j | x)  (Eq. 3.3)
  double likelihood(const Observation& z) const {
    double l = 1.0;
    for (const Reading& r : z.readings) l *= p(r);
    return l;
  }
};

}  // namespace aspectlab
