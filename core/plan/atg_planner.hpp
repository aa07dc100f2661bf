// Planning on the Aspect Transition Graph when the aspect is observed (Sec. 3.2, Figs. 3.4-3.5):
// the most probable path from the current aspect to one that affords the goal program
// (max Π P(x'|x,a), i.e. the shortest path under -log P, by Dijkstra), executed edge by edge and
// replanned from the aspect actually observed whenever an edge fails (Fig. 3.5: the handle out
// of reach); in an aspect that affords it, the goal program runs, and the planner is done.
// The aspect is taken as observed: the most probable aspect of the belief.
#pragma once
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "core/model/atg.hpp"
#include "core/plan/planner.hpp"

namespace aspectlab {

struct AtgPlan {
  std::vector<std::size_t> actions;
  std::vector<std::size_t> aspects;  // the aspect expected after each action
  double probability = 1;            // of every edge going as planned
};

// How surely running `program` from aspect x of `object` reads '+': Σ_x' P(x' | x, a, o) p(γ_a = + | x')
// (a program's state is read after it runs, in the aspect it leads to).
double affordance(const ObjectModel& m, std::size_t object, std::size_t program, std::size_t x);

std::optional<AtgPlan> most_probable_path(const Atg& g, std::size_t from, const std::function<bool(std::size_t)>& goal);

class AtgPlanner final : public Planner {
 public:
  // Plans on the ATG of `object`; an aspect affords the goal program where its affordance (the
  // chance that running it reads '+', as the filter and the model world read it) is >= 0.5.
  AtgPlanner(const ObjectModel& m, std::size_t goal_program, std::size_t object = 0);
  std::string name() const override { return "atg"; }
  void begin_episode() override;
  // Scores: for each action, the probability of the best plan that starts with it (0 if none).
  Decision select(const Belief& b, Rng& rng) override;
  bool decides_recognition() const override { return true; }  // a goal task: no belief threshold

  int replans() const { return replans_; }                                // edges that failed this episode
  const std::vector<std::string>& believed() const { return believed_; }  // the aspect taken before each action

 private:
  bool affords(std::size_t x) const;

  const ObjectModel& m_;
  std::size_t goal_;
  std::size_t object_;
  Atg atg_;
  std::optional<std::size_t> expected_;  // the aspect the last edge should lead to
  bool goal_ran_ = false;
  int replans_ = 0;
  std::vector<std::string> believed_;
};

}  // namespace aspectlab
