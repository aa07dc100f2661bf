// Acting by a POMDP policy (Sec. 5.1.1): the model's belief becomes a POMDP belief, every
// action is scored by its one-step lookahead on the policy's value function,
//   Q(b,a) = R(b,a) + γ Σ_o P(o|b,a) max_i b^{a,o}·α_i   (Eq. 5.1 at the successors),
// and the best is taken; a RECOGNIZE action ends the episode naming its object.
#pragma once
#include <memory>

#include "core/plan/object_pomdp.hpp"
#include "core/plan/planner.hpp"
#include "core/pomdp/belief_update.hpp"
#include "core/pomdp/policy.hpp"

namespace aspectlab {

class PomdpPlanner final : public Planner {
 public:
  PomdpPlanner(std::shared_ptr<const ObjectPomdp> task, std::shared_ptr<const pomdp::Policy> policy);
  std::string name() const override { return "pomdp"; }
  Decision select(const Belief& b, Rng& rng) override;
  bool decides_recognition() const override;

 private:
  std::shared_ptr<const ObjectPomdp> task_;
  std::shared_ptr<const pomdp::Policy> policy_;
  pomdp::BeliefUpdater updater_;
};

}  // namespace aspectlab
