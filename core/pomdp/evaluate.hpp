// Policy evaluation by simulation: N runs from states drawn from b0, acting by the policy on
// the exact belief, summing discounted rewards until the discount makes the rest negligible
// or a zero-reward absorbing state is reached; the mean with a 95% confidence interval.
#pragma once
#include <cstdint>

#include "core/pomdp/policy.hpp"
#include "core/pomdp/pomdp.hpp"

namespace aspectlab::pomdp {

struct Evaluation {
  int runs = 0;
  double mean_reward = 0;
  double ci95 = 0;  // half-width: mean ± ci95
  double mean_steps = 0;
};

Evaluation evaluate_policy(const Pomdp& m, const Policy& p, int runs, std::uint64_t seed, int max_steps = 0);

}  // namespace aspectlab::pomdp
