// A planner that plays a given list of actions in order and is done after the last: a script
// (`aspectlab sim run --actions ...`, a replay). It never recognises, so only the script ends
// the episode.
#pragma once
#include <limits>
#include <vector>

#include "core/plan/planner.hpp"

namespace aspectlab {

class ScriptedPlanner final : public Planner {
 public:
  ScriptedPlanner(std::size_t num_actions, std::vector<std::size_t> script)
      : num_actions_(num_actions), script_(std::move(script)) {}
  std::string name() const override { return "script"; }
  void begin_episode() override { next_ = 0; }
  Decision select(const Belief&, Rng&) override {
    Decision d;
    d.scores.assign(num_actions_, std::numeric_limits<double>::quiet_NaN());  // no criterion
    if (next_ >= script_.size())
      d.done = true;
    else
      d.action = script_[next_++];
    return d;
  }
  bool decides_recognition() const override { return true; }

 private:
  std::size_t num_actions_;
  std::vector<std::size_t> script_;
  std::size_t next_ = 0;
};

}  // namespace aspectlab
