// The Planner seam (docs/architecture.md, "The one loop"): given the current belief, choose the next
// action and say how each candidate scored, so a trace can show why.
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "core/belief/belief.hpp"
#include "core/util/rng.hpp"

namespace aspectlab {

struct Decision {
  std::size_t action = 0;
  std::vector<double> scores;  // one per action; the planner's criterion (MI in bits for "mi")
  // A planner that decides recognition itself (the POMDP's RECOGNIZE actions) names the object
  // here instead of acting; its pseudo-actions' scores come in extra_scores.
  std::optional<std::size_t> recognize;
  std::vector<std::pair<std::string, double>> extra_scores;
  // The planner has nothing left to do (its goal program ran, or no plan reaches the goal):
  // the episode ends without acting.
  bool done = false;
};

class Planner {
 public:
  virtual ~Planner() = default;
  virtual std::string name() const = 0;
  virtual void begin_episode() {}  // forget what the last episode left (a plan, counters)
  virtual Decision select(const Belief& b, Rng& rng) = 0;
  // True if the planner says when to recognise (then no belief threshold stops the episode).
  virtual bool decides_recognition() const { return false; }
};

}  // namespace aspectlab
