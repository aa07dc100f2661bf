// What each chosen action told about the object: I(o; z | a) at the belief the planner chose
// from, predicted through a (Eqs. 4.7, 4.9, object target), whatever planner chose it. A stalling
// planner shows as runs of actions that told nothing; the bridge issue's bar for MI in the sim
// world is no run longer than two. "Nothing" is less than 0.001 bits (a thousandth of what
// telling two equally likely objects apart is worth).
#pragma once
#include <memory>
#include <optional>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/plan/information.hpp"
#include "core/task/event_sink.hpp"

namespace aspectlab {

class InformationTally final : public EventSink {
 public:
  static constexpr double kNothingBits = 1e-3;
  explicit InformationTally(const ObjectModel& m);
  void begin_trial();
  void on_step(const Step& s) override;

  long actions() const { return actions_; }
  long uninformative_actions() const { return uninformative_; }
  int longest_uninformative_run() const { return longest_run_; }
  // {"actions", "uninformative_actions", "longest_uninformative_run", "threshold_bits"}
  nlohmann::json to_json() const;

 private:
  const ObjectModel& model_;
  std::vector<OutcomeTable> tables_;
  std::optional<Belief> before_;
  long actions_ = 0, uninformative_ = 0;
  int run_ = 0, longest_run_ = 0;
};

}  // namespace aspectlab
