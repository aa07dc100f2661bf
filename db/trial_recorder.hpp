// Writes one trial to the store: the row at start (RUNNING), each step as it happens (an
// EventSink), and the result at the end. A writer destroyed before finish() — an exception
// unwound through it — marks the trial FAILED with the reason, so no row is left RUNNING.
#pragma once
#include <string>

#include "core/model/object_model.hpp"
#include "core/task/episode.hpp"
#include "core/task/event_sink.hpp"
#include "db/store.hpp"

namespace aspectlab::db {

class TrialRecorder final : public EventSink {
 public:
  TrialRecorder(Store& store, const ObjectModel& model, const NewTrial& trial);
  ~TrialRecorder() override;
  TrialRecorder(const TrialRecorder&) = delete;
  TrialRecorder& operator=(const TrialRecorder&) = delete;

  std::int64_t trial_id() const { return trial_id_; }
  void on_step(const Step& s) override;
  // SUCCEEDED with the result, or CANCELLED if the episode was cancelled.
  void finish(const EpisodeResult& r);
  void fail(const std::string& reason);

 private:
  Store& store_;
  const ObjectModel& model_;
  std::int64_t trial_id_;
  bool finished_ = false;
};

}  // namespace aspectlab::db
