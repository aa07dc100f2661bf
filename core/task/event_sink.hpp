// The EventSink seam (docs/architecture.md, "The one loop"): every step of an episode is handed to a
// sink as it happens — the store writes it, the WebSocket channels stream it.
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "core/belief/belief.hpp"
#include "core/belief/belief_filter.hpp"
#include "core/model/observation.hpp"

namespace aspectlab {

struct Step {
  int index = 0;                      // 0 is the initial observation, before any action
  std::optional<std::size_t> action;  // the action taken to reach this step
  std::vector<double> scores;         // the planner's score of every candidate when it chose `action`
  std::vector<std::pair<std::string, double>> extra_scores;  // pseudo-actions (RECOGNIZE-<object>)
  std::optional<std::size_t> recognized;                     // set on the closing step of a planner that recognises
  Observation observation;                                   // z read after the action
  bool observation_explained = true;  // false if the model gave z probability 0 (belief kept as predicted)
  Belief belief;                      // after the correction
  std::optional<PoseEstimate> pose;   // where the filter puts the object, if it tracks pose
  double object_entropy_bits = 0;     // H(o)
  double state_entropy_bits = 0;      // H(o, x)
  std::string true_aspect;            // ground truth, shown in traces, never given to the planner
  // The filter's belief over aspects after predicting the action and before reading z (Eq. 4.1):
  // where the action was expected to lead. Empty at step 0 and on a recognising step.
  std::vector<double> predicted_aspects;
  std::optional<double> world_time_s;  // the world's clock at this step (World::clock_s)
};

class EventSink {
 public:
  virtual ~EventSink() = default;
  virtual void on_step(const Step& step) = 0;
};

// Drops every step: a trial nobody records or watches.
class NullSink final : public EventSink {
 public:
  void on_step(const Step&) override {}
};

// Hands each step to several sinks in order (e.g. the store, then the live channels).
class FanoutSink final : public EventSink {
 public:
  explicit FanoutSink(std::vector<EventSink*> sinks) : sinks_(std::move(sinks)) {}
  void on_step(const Step& s) override {
    for (EventSink* k : sinks_) k->on_step(s);
  }

 private:
  std::vector<EventSink*> sinks_;
};

}  // namespace aspectlab
