// The baseline: an action drawn uniformly from the model's actions (or from a given few),
// whatever the belief. With `explore` it is learning's exploration (Sec. 3.3: random skills
// before there is any model): it never recognises, so only the action budget ends an episode.
#pragma once
#include <limits>
#include <numeric>
#include <optional>
#include <vector>

#include "core/plan/planner.hpp"

namespace aspectlab {

class RandomPlanner final : public Planner {
 public:
  explicit RandomPlanner(std::size_t num_actions) : num_actions_(num_actions), candidates_(num_actions) {
    std::iota(candidates_.begin(), candidates_.end(), std::size_t(0));
  }
  // Draws from `candidates` only (e.g. the manual programs), exploring: no threshold stops it.
  // Its draws come from one Exploration stream of the learning seed, across all episodes.
  static RandomPlanner exploring(std::size_t num_actions, std::vector<std::size_t> candidates,
                                 std::uint64_t learning_seed) {
    RandomPlanner p(num_actions);
    p.candidates_ = std::move(candidates);
    p.explore_ = true;
    p.own_ = make_rng(learning_seed, Stream::Exploration);
    return p;
  }
  std::string name() const override { return explore_ ? "explore" : "random"; }
  Decision select(const Belief&, Rng& rng) override {
    Decision d;
    d.scores.assign(num_actions_, std::numeric_limits<double>::quiet_NaN());  // no criterion
    Rng& draw = own_ ? *own_ : rng;
    d.action = candidates_[std::uniform_int_distribution<std::size_t>(0, candidates_.size() - 1)(draw)];
    return d;
  }
  bool decides_recognition() const override { return explore_; }

 private:
  std::size_t num_actions_;
  std::vector<std::size_t> candidates_;
  bool explore_ = false;
  std::optional<Rng> own_;
};

}  // namespace aspectlab
