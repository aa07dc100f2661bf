// Greedy mutual-information action selection (Sec. 4.2): â = argmax_a I(x'; z | a) (Eq. 4.10),
// with I from Eq. 4.9 at the belief predicted through a (Eq. 4.1). Ties (within 1e-12 bits)
// are broken at random from the trial's planner stream. An action mask restricts the choice
// (e.g. to visual programs, Sec. 3.3.1) while every action's score is still reported.
#pragma once
#include "core/plan/information.hpp"
#include "core/plan/planner.hpp"

namespace aspectlab {

class MiPlanner final : public Planner {
 public:
  // `allowed[a]` false: never chosen; empty: every action may be.
  explicit MiPlanner(const ObjectModel& model, InformationTarget target = InformationTarget::State,
                     std::vector<bool> allowed = {});
  std::string name() const override { return "mi"; }
  Decision select(const Belief& b, Rng& rng) override;

  // I(x'; z | a) for every action a at belief b.
  std::vector<double> scores(const Belief& b) const;

 private:
  const ObjectModel& model_;
  InformationTarget target_;
  std::vector<bool> allowed_;
  std::vector<OutcomeTable> tables_;  // one per action; depends on the model only
};

}  // namespace aspectlab
