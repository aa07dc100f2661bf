// Greedy mutual-information action selection (Sec. 4.2): â = argmax_a I(x'; z | a) (Eq. 4.10),
// with I from Eq. 4.9 at the belief predicted through a (Eq. 4.1). Ties (within 1e-12 bits)
// are broken at random from the trial's planner stream. An action mask restricts the choice
// (e.g. to visual programs, Sec. 3.3.1) while every action's score is still reported.
//
// Beyond the dissertation: the planner may look `horizon` actions ahead, and further (up to
// `max_depth`) when that tells nothing (every allowed score zero) or cannot choose (all
// equal). The value of a is what it tells plus what the best next action then tells,
// discounted by γ per action, in expectation over a's outcomes,
//   V_1(b,a) = I(x'; z | a),   V_d(b,a) = V_1(b,a) + γ Σ_z Pr(z | a) max_a' V_{d-1}(b^{a,z}, a'),
// and the reported scores are those V_d. A horizon of 2 sees what an action makes possible
// (PULL tells nothing itself but brings the box where ROTATE-X can tell, Fig. 4.6), which one
// step cannot; γ < 1 prefers the sequence that tells as much sooner, so the planner takes the
// shorter of two plans (undiscounted, "nothing now, then LOOK" ties with "LOOK now"). The sum
// leaves out the least likely outcomes, together at most `dropped_share` of Pr(z | a), and any
// less likely than 1e-6: a learned model reads every program a little noisily, so an action has
// 2^k outcomes of which a few carry nearly all the mass, and V_d drops by at most that share
// times the bits the rest of the lookahead can tell. With horizon and max_depth 1 it is the
// dissertation's one-step planner ("mi-greedy").
#pragma once
#include "core/plan/information.hpp"
#include "core/plan/planner.hpp"

namespace aspectlab {

// How far the planner looks ahead, and when it looks further (see above).
struct MiLookahead {
  int horizon = 1;           // actions always looked ahead
  int max_depth = 3;         // at most this many when stalled
  double discount = 1.0;     // γ
  double dropped_share = 0;  // the least likely outcomes, together at most this share, not followed
  static MiLookahead one_step() { return {1, 1, 1.0, 0}; }  // the dissertation's planner
};

class MiPlanner final : public Planner {
 public:
  // `allowed[a]` false: never chosen; empty: every action may be.
  explicit MiPlanner(const ObjectModel& model, InformationTarget target = InformationTarget::State,
                     std::vector<bool> allowed = {}, MiLookahead lookahead = {});
  std::string name() const override;
  Decision select(const Belief& b, Rng& rng) override;

  // I(x'; z | a) for every action a at belief b.
  std::vector<double> scores(const Belief& b) const;
  // V_depth(b, a) for every action a (allowed or not; the max inside is over allowed actions).
  std::vector<double> lookahead_scores(const Belief& b, int depth) const;
  // How many actions the last select looked ahead (the horizon, or more when that was stalled).
  int last_depth() const { return last_depth_; }

 private:
  const ObjectModel& model_;
  InformationTarget target_;
  std::vector<bool> allowed_;
  std::vector<OutcomeTable> tables_;  // one per action; depends on the model only
  std::vector<std::size_t> alike_;    // [a]: the first action whose value is always a's
  MiLookahead lookahead_;
  int last_depth_ = 1;
  double value(const Belief& b, std::size_t a, int depth) const;
};

}  // namespace aspectlab
