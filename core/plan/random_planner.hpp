// The baseline: an action drawn uniformly from the model's actions, whatever the belief.
#pragma once
#include <limits>

#include "core/plan/planner.hpp"

namespace aspectlab {

class RandomPlanner final : public Planner {
 public:
  explicit RandomPlanner(std::size_t num_actions) : num_actions_(num_actions) {}
  std::string name() const override { return "random"; }
  Decision select(const Belief&, Rng& rng) override {
    Decision d;
    d.scores.assign(num_actions_, std::numeric_limits<double>::quiet_NaN());  // no criterion
    d.action = std::uniform_int_distribution<std::size_t>(0, num_actions_ - 1)(rng);
    return d;
  }

 private:
  std::size_t num_actions_;
};

}  // namespace aspectlab
