// A trial's messages on the live channels (/belief, /plan/trace, /atg, /camera, /scene), built
// from its step records and frames: one code for what a running task streams and for what a
// stored trial replays (GET /api/v1/trials/{id}/messages, the dashboard's MCAP export). Replayed
// messages are timed by the world's clock: simulated time in the sim world, one second per step
// in the model world, which has no clock.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/model/object_model.hpp"
#include "db/store.hpp"

namespace aspectlab::server {

// Which task and trial a message belongs to; task_id 0 for a trial that ran as no task.
struct TrialTag {
  std::int64_t task_id = 0;
  std::int64_t trial_id = 0;
};

// Each object's ATG (Ch. 3), as /atg carries them.
nlohmann::json atg_graphs(const ObjectModel& m);

// step: a step record's data (step_to_json).
nlohmann::json belief_message(const nlohmann::json& step, const TrialTag& tag);
nlohmann::json plan_trace_message(const nlohmann::json& step, const TrialTag& tag, const std::string& scenario);
nlohmann::json plan_result_message(const nlohmann::json& result, const TrialTag& tag, const std::string& scenario);
nlohmann::json atg_message(const nlohmann::json& graphs, const std::string& model, const nlohmann::json& step,
                           const TrialTag& tag);

struct TimedMessage {
  std::string topic;
  std::uint64_t time_ns = 0;
  nlohmann::json data;
};

// Every message a stored trial put on the channels, in time order. The ATGs are those of the
// model it ran with (nullptr when that model is gone: no /atg then).
std::vector<TimedMessage> replay_trial(const db::TrialRecord& trial, const std::vector<db::StepRecord>& steps,
                                       const std::vector<db::FrameRecord>& frames, const ObjectModel* model);

}  // namespace aspectlab::server
