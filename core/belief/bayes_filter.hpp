// The exact discrete Bayes filter over (object, aspect) (Sec. 4.1):
//   prediction  bel̄(o,x') = Σ_x P(x' | a, x, o) bel(o,x)          (Eq. 4.1)
//   correction  bel(o,x')  = η p(z | x') bel̄(o,x')                 (Eq. 4.2, with p(z|x') from Eq. 3.3)
#pragma once
#include "core/belief/belief_filter.hpp"

namespace aspectlab {

// Free functions so planners can look ahead without a filter object.
Belief predict(const ObjectModel& m, const Belief& b, std::size_t action);  // Eq. 4.1
// Returns false (and leaves b untouched) if η would be undefined.
bool correct(const ObjectModel& m, Belief& b, const Observation& z);  // Eq. 4.2

class BayesFilter final : public BeliefFilter {
 public:
  explicit BayesFilter(const ObjectModel& model) : model_(model), belief_(Belief::prior(model)) {}
  std::string name() const override { return "bayes"; }
  void reset() override { belief_ = Belief::prior(model_); }
  void predict(std::size_t action) override { belief_ = aspectlab::predict(model_, belief_, action); }
  bool correct(const Observation& z) override { return aspectlab::correct(model_, belief_, z); }
  const Belief& belief() const override { return belief_; }

 private:
  const ObjectModel& model_;
  Belief belief_;
};

}  // namespace aspectlab
