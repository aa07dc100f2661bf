// The filter of a robot that has no object model yet (learning's exploration, Sec. 3.3): it
// holds a uniform belief over the objects, with one aspect standing for "not modelled", and
// learns nothing from what it observes. It lets exploration run through the one loop.
#pragma once
#include "core/belief/belief_filter.hpp"

namespace aspectlab {

class NoBelief final : public BeliefFilter {
 public:
  explicit NoBelief(std::size_t objects)
      : belief_(Eigen::MatrixXd::Constant(Eigen::Index(objects), 1, 1.0 / double(std::max<std::size_t>(objects, 1)))) {}
  std::string name() const override { return "none"; }
  void reset() override {}
  void predict(std::size_t) override {}
  bool correct(const Observation&) override { return true; }
  const Belief& belief() const override { return belief_; }

 private:
  Belief belief_;
};

}  // namespace aspectlab
