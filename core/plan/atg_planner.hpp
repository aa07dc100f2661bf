// Planning on the Aspect Transition Graph (Sec. 3.2, Figs. 3.4-3.5): the robot acts to reach an
// aspect from which the goal program (LIFT, PLACE) reads '+'. What each aspect is worth is the
// chance of that, discounted per action before it, by value iteration on the model's transitions:
//   V(x) = max( aff(x), γ max_a Σ_x' P(x' | x, a, o) V(x') ),  aff(x) = Σ_x' P(x' | x, g, o) p(γ_g = + | x')
// so an action whose outcome the model spreads over several aspects (a grasp seen with and without
// the arm hiding the feature) counts all of them. The planner weighs each action by the belief
// over aspects (Q_MDP), runs the goal program once it is worth more than acting on, and is then
// done; an edge whose outcome is not the expected aspect counts as a replan (Fig. 3.5: the handle
// out of reach). The plan it shows follows the best action along its most probable successor.
#pragma once
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "core/model/object_model.hpp"
#include "core/plan/planner.hpp"

namespace aspectlab {

struct AtgPlan {
  std::vector<std::size_t> actions;  // ending with the goal program
  std::vector<std::size_t> aspects;  // the aspect expected after each action but the last
  double value = 0;                  // V of the aspect it starts from
};

// How surely running `program` from aspect x of `object` reads '+': Σ_x' P(x' | x, a, o) p(γ_a = + | x')
// (a program's state is read after it runs, in the aspect it leads to).
double affordance(const ObjectModel& m, std::size_t object, std::size_t program, std::size_t x);

// V and Q of the equation above, by value iteration until no value moves by 1e-9.
struct AtgValues {
  std::size_t goal = 0;
  double discount = 0.9;
  std::vector<double> affordance;           // aff(x)
  std::vector<std::vector<double>> action;  // Q(x, a) = γ Σ_x' P(x' | x, a, o) V(x'), for a != goal
  std::vector<double> value;                // V(x)
};
AtgValues atg_values(const ObjectModel& m, std::size_t object, std::size_t goal, double discount = 0.9);

// The plan the values give from aspect x: the best action, its most probable successor, and on,
// until the goal program is the best choice; none when no aspect within reach affords the goal.
std::optional<AtgPlan> atg_plan(const ObjectModel& m, const AtgValues& v, std::size_t object, std::size_t from);

class AtgPlanner final : public Planner {
 public:
  AtgPlanner(const ObjectModel& m, std::size_t goal_program, std::size_t object = 0);
  std::string name() const override { return "atg"; }
  void begin_episode() override;
  // Scores: Σ_x b(x) Q(x, a) for each action, Σ_x b(x) aff(x) for the goal program.
  Decision select(const Belief& b, Rng& rng) override;
  bool decides_recognition() const override { return true; }  // a goal task: no belief threshold

  int replans() const { return replans_; }                                // edges that failed this episode
  const std::vector<std::string>& believed() const { return believed_; }  // the aspect taken before each action
  const AtgValues& values() const { return values_; }

 private:
  const ObjectModel& m_;
  std::size_t goal_;
  std::size_t object_;
  AtgValues values_;
  std::optional<std::size_t> expected_;  // the aspect the last action should lead to
  bool goal_ran_ = false;
  int replans_ = 0;
  std::vector<std::string> believed_;
};

}  // namespace aspectlab
