#include "db/trial_recorder.hpp"

#include "core/task/step_json.hpp"

namespace aspectlab::db {

TrialRecorder::TrialRecorder(Store& store, const ObjectModel& model, const NewTrial& trial)
    : store_(store), model_(model), trial_id_(store.begin_trial(trial)) {}

TrialRecorder::~TrialRecorder() {
  if (finished_) return;
  try {
    store_.finish_trial(trial_id_, RunStatus::Failed, "aborted before the episode ended", nullptr);
  } catch (...) {  // a destructor must not throw; the row is marked at the next open instead
  }
}

void TrialRecorder::on_step(const Step& s) {
  store_.append_step(trial_id_, s.index, s.action ? std::optional(model_.programs[*s.action].name) : std::nullopt,
                     step_to_json(model_, s));
}

void TrialRecorder::finish(const EpisodeResult& r) {
  const bool cancelled = r.reason == StopReason::Cancelled;
  store_.finish_trial(trial_id_, cancelled ? RunStatus::Cancelled : RunStatus::Succeeded,
                      cancelled ? std::optional<std::string>("cancelled") : std::nullopt, result_to_json(model_, r));
  finished_ = true;
}

void TrialRecorder::fail(const std::string& reason) {
  store_.finish_trial(trial_id_, RunStatus::Failed, reason, nullptr);
  finished_ = true;
}

}  // namespace aspectlab::db
