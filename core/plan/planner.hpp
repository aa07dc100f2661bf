// The Planner seam (DESIGN.md, "The one loop"): given the current belief, choose the next
// action and say how each candidate scored, so a trace can show why.
#pragma once
#include <string>
#include <vector>

#include "core/belief/belief.hpp"
#include "core/util/rng.hpp"

namespace aspectlab {

struct Decision {
  std::size_t action = 0;
  std::vector<double> scores;  // one per action; the planner's criterion (MI in bits for "mi")
};

class Planner {
 public:
  virtual ~Planner() = default;
  virtual std::string name() const = 0;
  virtual Decision select(const Belief& b, Rng& rng) = 0;
};

}  // namespace aspectlab
