// POMDPs built from an object model (Ch. 5): states are the (object, aspect) pairs plus a
// Sink; T comes from P(x'|x,a,o); an observation is the joint state of the programs read
// after the action (bit j = program observed_programs(a)[j]), with Ω from Eq. 3.3.
//  - Recognition (Sec. 5.2.2): one RECOGNIZE-<object> action per object, each leading to the
//    Sink (Eq. 5.4), rewarded by Pr(o_i | x) (Eq. 5.5): 1 in the states of object i, 0
//    elsewhere, nothing else rewarded (the default, as the dissertation). `tuned()` adds a
//    penalty for a wrong answer and a cost per action (the lab's earlier reward, kept to compare).
//  - Goal (Sec. 5.2.1): the goal is a program state z_g (e.g. γ(TRACK-tag4) = +) and the
//    reward is R = Pr(z_g | x, a) (Eq. 5.3).
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "core/belief/belief.hpp"
#include "core/model/object_model.hpp"
#include "core/pomdp/pomdp.hpp"

namespace aspectlab {

struct RecognitionRewards {
  double correct = 1.0;  // Eq. 5.5: Pr(o_i | x) = 1 in object i's states
  double wrong = 0.0;    //          and 0 in the others
  double action_cost = 0.0;
  double discount = 0.95;
  static RecognitionRewards tuned() { return {10.0, -100.0, -0.5, 0.95}; }
};

struct GoalSpec {
  std::size_t program = 0;
  Gamma gamma = Gamma::Plus;
  double discount = 0.95;
};

class ObjectPomdp {
 public:
  static ObjectPomdp recognition(const ObjectModel& m, const RecognitionRewards& r = {});
  static ObjectPomdp goal(const ObjectModel& m, const GoalSpec& g);

  const pomdp::Pomdp& pomdp() const { return pomdp_; }
  int state(std::size_t object, std::size_t aspect) const { return int(object * num_aspects_ + aspect); }
  int sink() const { return pomdp_.num_states - 1; }
  // POMDP action -> model program, or the object a RECOGNIZE action names.
  std::optional<std::size_t> program_of(int action) const;
  std::optional<std::size_t> recognized_by(int action) const;
  // The POMDP observation index of what the world returned after `program`.
  int observation_of(std::size_t program, const Observation& z) const;
  pomdp::SparseVector belief(const Belief& b) const;  // the model's belief as a POMDP belief
  // {"kind": "recognize"|"goal", ...}: what makes two tasks the same (for caching a policy).
  const std::string& key() const { return key_; }

 private:
  ObjectPomdp(const ObjectModel& m, int extra_actions);
  void fill_dynamics(const ObjectModel& m);

  pomdp::Pomdp pomdp_;
  std::size_t num_aspects_ = 0, num_objects_ = 0, num_programs_ = 0;
  std::vector<std::vector<std::size_t>> observed_;  // [program] -> programs read after it
  std::string key_;
};

}  // namespace aspectlab
