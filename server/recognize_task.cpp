#include "server/recognize_task.hpp"

#include <chrono>
#include <optional>
#include <random>
#include <thread>

#include "app/experiments.hpp"
#include "app/policy_cache.hpp"
#include "app/worlds.hpp"
#include "core/plan/planner_registry.hpp"
#include "core/task/step_json.hpp"
#include "core/world/model_world.hpp"
#include "db/trial_recorder.hpp"
#include "server/json_fields.hpp"
#include "server/sim_stream.hpp"
#include "server/trial_messages.hpp"

namespace aspectlab::server {

using namespace app;  // the application layer: catalog, worlds, policies, versions

using nlohmann::json;

json RecognizeRequest::to_json() const {
  return {{"kind", "recognize"},
          {"scenario", scenario},
          {"planner", planner},
          {"filter", filter},
          {"world", world},
          {"object", object ? json(*object) : json(nullptr)},
          {"seed", seed},
          {"max_actions", max_actions},
          {"threshold", threshold},
          {"step_delay_ms", step_delay_ms},
          {"frame_rate", frame_rate},
          {"real_time_factor", real_time_factor}};
}

namespace {

template <class Entries>
std::string list_names(const Entries& v) {
  std::string s;
  for (const auto& e : v) s += (s.empty() ? "" : ", ") + e;
  return s;
}

std::vector<std::string> names_of(const std::vector<NamedEntry>& v) {
  std::vector<std::string> out;
  for (const NamedEntry& e : v) out.push_back(e.name);
  return out;
}

}  // namespace

RecognizeRequest parse_recognize_request(const json& body, const Catalog& catalog) {
  JsonFields f(body);
  RecognizeRequest r;
  f.required_string("kind");  // checked by the caller
  r.scenario = f.required_string("scenario");
  r.planner = f.string("planner").value_or("mi");
  r.filter = f.string("filter").value_or("bayes");
  if (const auto belief = f.string("belief")) {  // "exact" | "particles": the same choice by its other name
    if (*belief != "exact" && *belief != "particles")
      throw ApiError(422, "unknown_filter", "no belief '" + *belief + "'; known: exact, particles", "/belief");
    r.filter = *belief == "exact" ? "bayes" : "particles";
  }
  r.world = f.string("world").value_or("model");
  r.object = f.string("object");
  const auto seed = f.integer("seed", 0, INT64_MAX);
  r.max_actions = int(f.integer("max_actions", 1, 1000).value_or(20));
  r.threshold = f.number("threshold", 0.5, 1.0).value_or(0.99);
  r.step_delay_ms = int(f.integer("step_delay_ms", 0, 10000).value_or(0));
  r.frame_rate = f.number("frame_rate", 0, 30).value_or(10);
  r.real_time_factor = f.number("real_time_factor", 0, 100).value_or(1);
  // Slower than a hundredth of real time a trial would outlast anyone watching it (1e-6 is 11 days
  // per simulated second): 0 (flat out) or from 0.01.
  if (r.real_time_factor > 0 && r.real_time_factor < 0.01)
    throw ApiError(422, "invalid_value", "field 'real_time_factor' must be 0 or from 0.01 to 100", "/real_time_factor");
  f.no_other_fields();

  const Scenario* s = catalog.find(r.scenario);
  if (!s)
    throw ApiError(422, "unknown_scenario", "no scenario '" + r.scenario + "'; known: " + list_names(catalog.names()),
                   "/scenario");
  if (!is_planner(r.planner))
    throw ApiError(422, "unknown_planner",
                   "no planner '" + r.planner + "'; known: " + list_names(names_of(planner_names())), "/planner");
  if (!make_filter(r.filter, *s->model))
    throw ApiError(422, "unknown_filter",
                   "no filter '" + r.filter + "'; known: " + list_names(names_of(filter_names())), "/filter");
  if (!is_world(r.world))
    throw ApiError(422, "unknown_world", "no world '" + r.world + "'; known: model, sim", "/world");
  if (r.world == "sim" && !s->scene)
    throw ApiError(422, "no_scene",
                   "scenario '" + r.scenario + "' has no scene file (data/scenes/" + r.scenario + ".json) to simulate",
                   "/world");
  if (r.object && !s->model->find_object(*r.object)) {
    std::vector<std::string> objs;
    for (const auto& o : s->model->objects) objs.push_back(o.name);
    throw ApiError(422, "unknown_object",
                   "scenario '" + r.scenario + "' has no object '" + *r.object + "'; known: " + list_names(objs),
                   "/object");
  }
  r.seed = seed ? std::uint64_t(*seed) : std::uint64_t(std::random_device{}() & 0x7fffffff);
  return r;
}

namespace {

// Streams each step to the live channels and paces the trial for a watching person.
class LiveSink final : public EventSink {
 public:
  LiveSink(ChannelHub& hub, const ObjectModel& m, TrialTag tag, const std::string& scenario, TaskContext& ctx,
           int max_actions, int delay_ms)
      : hub_(hub),
        m_(m),
        tag_(tag),
        scenario_(scenario),
        ctx_(ctx),
        max_(max_actions),
        delay_ms_(delay_ms),
        graphs_(atg_graphs(m)) {}

  void on_step(const Step& s) override {
    const json step = step_to_json(m_, s);
    hub_.publish("/belief", belief_message(step, tag_));
    hub_.publish("/plan/trace", plan_trace_message(step, tag_, scenario_));
    hub_.publish("/atg", atg_message(graphs_, m_.name, step, tag_));
    ctx_.set_progress({{"step", s.index}, {"max_actions", max_}});
    pause();
  }

 private:
  void pause() {
    using namespace std::chrono;
    ctx_.cancel_token().wait_until(steady_clock::now() + milliseconds(delay_ms_));
  }

  ChannelHub& hub_;
  const ObjectModel& m_;
  TrialTag tag_;
  std::string scenario_;
  TaskContext& ctx_;
  int max_;
  int delay_ms_;
  json graphs_;  // one ATG per object, built once
};

// A sim trial's frames, streamed live as they come and stored with the trial step by step (one
// transaction per step, not per frame), so the stored trial replays its camera and scene.
// Past kMaxStoredFrameBytes a trial's further frames are streamed but not stored.
class FrameRecorder final : public EventSink {
 public:
  static constexpr std::size_t kMaxStoredFrameBytes = 64u << 20;

  FrameRecorder(db::Store& store, ChannelHub& hub, std::int64_t task_id)
      : store_(store), hub_(hub), task_id_(task_id) {}

  void on_frame(const sim::SimFrame& f) {
    db::FrameRecord r = encode_frame(f);
    const std::uint64_t t = now_ns();
    hub_.publish("/camera", compressed_image(r, task_id_, t));
    hub_.publish("/scene", scene_update(r, task_id_, t));
    if (!trial_id_ || stored_bytes_ + r.jpeg.size() > kMaxStoredFrameBytes) return;
    stored_bytes_ += r.jpeg.size();
    r.frame_index = next_index_++;
    pending_.push_back(std::move(r));
  }
  void set_trial(std::int64_t trial_id) { trial_id_ = trial_id; }
  void on_step(const Step& s) override {
    last_step_ = s.index;
    flush();
  }
  void finish() { flush(); }  // frames after the last step (a last observation's) belong to it

 private:
  void flush() {
    for (db::FrameRecord& r : pending_) r.step_index = last_step_;
    store_.append_frames(trial_id_, pending_);
    pending_.clear();
  }
  db::Store& store_;
  ChannelHub& hub_;
  std::int64_t task_id_;
  std::int64_t trial_id_ = 0;
  int next_index_ = 0, last_step_ = 0;
  std::size_t stored_bytes_ = 0;
  std::vector<db::FrameRecord> pending_;
};

}  // namespace

TaskBody make_recognize_task(RecognizeRequest req, const Scenario& scenario, db::Store& store, ChannelHub& hub) {
  return [req = std::move(req), model = scenario.model, model_id = scenario.model_id, scene = scenario.scene, &store,
          &hub](TaskContext& ctx) {
    if (req.planner.rfind("pomdp", 0) == 0)
      ctx.set_progress({{"step", 0}, {"max_actions", req.max_actions}, {"phase", "solving the POMDP"}});
    // A first pomdp task solves the recognition POMDP: its bounds go out as task progress.
    auto solving = [&ctx, &req](const pomdp::SolverProgress& p) {
      ctx.set_progress(
          {{"step", 0},
           {"max_actions", req.max_actions},
           {"phase", "solving the POMDP"},
           {"solver",
            {{"time_s", p.time_s}, {"lower", p.lower}, {"upper", p.upper}, {"alpha_vectors", p.alpha_vectors}}}});
    };
    // The solve heeds the task's cancel: a cancelled task stops solving at once, and the episode
    // below ends before its first action.
    auto planner =
        make_planner(req.planner, *model,
                     stored_policies(store, model_id, {}, Termination().with_cancel(ctx.cancel_token()), solving));
    auto filter = make_filter(req.filter, *model);
    std::unique_ptr<World> world_ptr;
    FrameRecorder frames(store, hub, ctx.id());
    if (req.world == "sim") {
      sim::SimOptions options;
      options.frame_rate = req.frame_rate;
      options.real_time_factor = req.real_time_factor;
      options.stop = Termination().with_cancel(ctx.cancel_token());
      if (req.frame_rate > 0) options.on_frame = [&frames](const sim::SimFrame& f) { frames.on_frame(f); };
      world_ptr = std::make_unique<sim::SimWorld>(scene, *model, std::move(options));
    } else {
      world_ptr = std::make_unique<ModelWorld>(*model);
    }
    World& world = *world_ptr;
    Presentation presentation;
    if (req.object) presentation.object = model->find_object(*req.object);

    json parameters = req.to_json();
    parameters["task_id"] = ctx.id();
    db::TrialRecorder recorder(store, *model,
                               batch_trial(std::nullopt, model_id, req.scenario, req.planner, parameters, req.seed));
    ctx.set_trial(recorder.trial_id());
    frames.set_trial(recorder.trial_id());
    hub.publish("/log", {{"level", "info"},
                         {"message", "task " + std::to_string(ctx.id()) + ": trial " +
                                         std::to_string(recorder.trial_id()) + " started (" + req.scenario + ", " +
                                         req.planner + ", seed " + std::to_string(req.seed) + ")"}});

    const TrialTag tag{ctx.id(), recorder.trial_id()};
    LiveSink live(hub, *model, tag, req.scenario, ctx, req.max_actions, req.step_delay_ms);
    FanoutSink sinks({&recorder, &frames, &live});
    EpisodeConfig config;
    config.max_actions = req.max_actions;
    config.recognition_threshold = req.threshold;
    config.stop = Termination().with_cancel(ctx.cancel_token());
    const EpisodeResult r = run_episode(world, *filter, *planner, sinks, presentation, req.seed, config);
    frames.finish();
    recorder.finish(r);

    const json result = result_to_json(*model, r);
    hub.publish("/plan/trace", plan_result_message(result, tag, req.scenario));
    hub.publish("/log", {{"level", "info"},
                         {"message", "task " + std::to_string(ctx.id()) + ": " + std::string(to_string(r.reason)) +
                                         ", recognized " + result["recognized"].get<std::string>() + " (truth " +
                                         result["truth"].get<std::string>() + ") after " + std::to_string(r.actions) +
                                         " actions"}});
    return TaskOutcome{r.reason == StopReason::Cancelled ? TaskStatus::Cancelled : TaskStatus::Succeeded, nullptr,
                       nullptr};
  };
}

}  // namespace aspectlab::server
