#include "server/trial_messages.hpp"

#include <algorithm>
#include <cmath>

#include "core/model/atg.hpp"
#include "server/sim_stream.hpp"

namespace aspectlab::server {

using nlohmann::json;

namespace {

json tagged(const TrialTag& tag) {
  json m = json::object();
  if (tag.task_id) m["task_id"] = tag.task_id;
  m["trial_id"] = tag.trial_id;
  return m;
}

std::uint64_t to_ns(double seconds) { return std::uint64_t(std::llround(std::max(0.0, seconds) * 1e9)); }

}  // namespace

json atg_graphs(const ObjectModel& m) {
  json graphs = json::array();
  for (std::size_t o = 0; o < m.num_objects(); ++o) graphs.push_back(atg_to_json(m, build_atg(m, o)));
  return graphs;
}

json belief_message(const json& step, const TrialTag& tag) {
  json m = tagged(tag);
  m["step"] = step.at("index");
  m["objects"] = step.at("belief").at("objects");
  m["aspects"] = step.at("belief").at("aspects");
  m["entropy"] = step.at("entropy");
  return m;
}

json plan_trace_message(const json& step, const TrialTag& tag, const std::string& scenario) {
  json m = tagged(tag);
  m["scenario"] = scenario;
  m["step"] = step;
  return m;
}

json plan_result_message(const json& result, const TrialTag& tag, const std::string& scenario) {
  json m = tagged(tag);
  m["scenario"] = scenario;
  m["result"] = result;
  return m;
}

// The ATG with where the belief is on it: "expected" is the filter's prediction before the
// observation corrected it (Eq. 4.1).
json atg_message(const json& graphs, const std::string& model, const json& step, const TrialTag& tag) {
  json m = tagged(tag);
  m["model"] = model;
  m["step"] = step.at("index");
  m["graphs"] = graphs;
  m["aspects"] = step.at("belief").at("aspects");
  if (const auto p = step.find("predicted_aspects"); p != step.end() && step.at("action").is_string()) {
    m["action"] = step.at("action");
    m["expected"] = *p;
  }
  return m;
}

std::vector<TimedMessage> replay_trial(const db::TrialRecord& trial, const std::vector<db::StepRecord>& steps,
                                       const std::vector<db::FrameRecord>& frames, const ObjectModel* model) {
  const TrialTag tag{trial.parameters.value("task_id", std::int64_t{0}), trial.id};
  const json graphs = model ? atg_graphs(*model) : json();
  std::vector<TimedMessage> out;
  std::uint64_t last = 0;
  for (const db::StepRecord& s : steps) {
    const auto clock = s.data.find("world_time_s");
    const std::uint64_t t = clock != s.data.end() ? to_ns(clock->get<double>()) : to_ns(double(s.index));
    last = std::max(last, t);
    out.push_back({"/belief", t, belief_message(s.data, tag)});
    out.push_back({"/plan/trace", t, plan_trace_message(s.data, tag, trial.scenario)});
    if (model) out.push_back({"/atg", t, atg_message(graphs, model->name, s.data, tag)});
  }
  for (const db::FrameRecord& f : frames) {
    const std::uint64_t t = to_ns(f.sim_time_s);
    out.push_back({"/camera", t, compressed_image(f, tag.task_id, t)});
    out.push_back({"/scene", t, scene_update(f, tag.task_id, t)});
  }
  if (!trial.result.is_null())
    out.push_back({"/plan/trace", last, plan_result_message(trial.result, tag, trial.scenario)});
  std::stable_sort(out.begin(), out.end(),
                   [](const TimedMessage& a, const TimedMessage& b) { return a.time_ns < b.time_ns; });
  return out;
}

}  // namespace aspectlab::server
