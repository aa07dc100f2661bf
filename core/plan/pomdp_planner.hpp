// Acting by a POMDP policy (Sec. 5.1.1): the model's belief becomes a POMDP belief, every
// action is scored by its one-step lookahead on the policy's value function,
//   Q(b,a) = R(b,a) + γ Σ_o P(o|b,a) max_i b^{a,o}·α_i   (Eq. 5.1 at the successors),
// and the best is taken; a RECOGNIZE action ends the episode naming its object. Trials meet the
// same beliefs again and again (every trial that starts with the same view): a decision is
// remembered by its exact belief and given again, the same bits as computing it anew.
#pragma once
#include <cstdint>
#include <memory>
#include <unordered_map>
#include <vector>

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
  struct Remembered {
    pomdp::SparseVector belief;
    Decision decision;
  };
  static constexpr std::size_t kMaxRemembered = 100'000;                   // then forgotten all at once
  std::unordered_map<std::uint64_t, std::vector<Remembered>> remembered_;  // by belief_hash
  std::size_t remembered_count_ = 0;
  Decision decide(const pomdp::SparseVector& sb);
};

}  // namespace aspectlab
