#include "server/recognize_task.hpp"

#include <chrono>
#include <optional>
#include <random>
#include <thread>

#include "app/experiments.hpp"
#include "app/policy_cache.hpp"
#include "app/worlds.hpp"
#include "core/belief/bayes_filter.hpp"
#include "core/model/atg.hpp"
#include "core/plan/planner_registry.hpp"
#include "core/task/step_json.hpp"
#include "core/world/model_world.hpp"
#include "db/trial_recorder.hpp"
#include "server/json_fields.hpp"
#include "server/sim_stream.hpp"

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
  LiveSink(ChannelHub& hub, const ObjectModel& m, std::int64_t task, std::int64_t trial, const std::string& scenario,
           TaskContext& ctx, int max_actions, int delay_ms)
      : hub_(hub),
        m_(m),
        task_(task),
        trial_(trial),
        scenario_(scenario),
        ctx_(ctx),
        max_(max_actions),
        delay_ms_(delay_ms),
        graphs_(json::array()) {
    for (std::size_t o = 0; o < m.num_objects(); ++o) graphs_.push_back(atg_to_json(m, build_atg(m, o)));
  }

  void on_step(const Step& s) override {
    json b = belief_to_json(m_, s.belief);
    hub_.publish("/belief",
                 {{"task_id", task_},
                  {"trial_id", trial_},
                  {"step", s.index},
                  {"objects", b["objects"]},
                  {"aspects", b["aspects"]},
                  {"entropy", {{"object_bits", s.object_entropy_bits}, {"state_bits", s.state_entropy_bits}}}});
    hub_.publish("/plan/trace", {{"task_id", task_},
                                 {"trial_id", trial_},
                                 {"scenario", scenario_},
                                 {"step", step_to_json(m_, s)},
                                 {"result", nullptr}});
    publish_atg(s, b["aspects"]);
    previous_ = s.belief;
    ctx_.set_progress({{"step", s.index}, {"max_actions", max_}});
    pause();
  }

 private:
  void pause() {
    using namespace std::chrono;
    ctx_.cancel_token().wait_until(steady_clock::now() + milliseconds(delay_ms_));
  }

  // The ATG with where the belief is on it: the expected aspects are the prediction of the
  // belief before the action (Eq. 4.1), which the observation then corrected.
  void publish_atg(const Step& s, const json& aspects) {
    json m = {{"task_id", task_}, {"trial_id", trial_}, {"model", m_.name},
              {"step", s.index},  {"graphs", graphs_},  {"aspects", aspects}};
    if (s.action && previous_) {
      m["action"] = m_.programs[*s.action].name;
      const Eigen::VectorXd expected = predict(m_, *previous_, *s.action).aspects();
      json e = json::object();
      for (std::size_t x = 0; x < m_.num_aspects(); ++x) e[m_.aspects[x].name] = expected[Eigen::Index(x)];
      m["expected"] = std::move(e);
    }
    hub_.publish("/atg", m);
  }

  ChannelHub& hub_;
  const ObjectModel& m_;
  std::int64_t task_, trial_;
  std::string scenario_;
  TaskContext& ctx_;
  int max_;
  int delay_ms_;
  json graphs_;                     // one ATG per object, built once
  std::optional<Belief> previous_;  // the belief after the step before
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
    if (req.world == "sim") {
      sim::SimOptions options;
      options.frame_rate = req.frame_rate;
      options.real_time_factor = req.real_time_factor;
      options.stop = Termination().with_cancel(ctx.cancel_token());
      if (req.frame_rate > 0)
        options.on_frame = [&hub, task = ctx.id()](const sim::SimFrame& f) {
          const std::uint64_t t = now_ns();
          hub.publish("/camera", compressed_image(f, task, t));
          hub.publish("/scene", scene_update(f, task, t));
        };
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
    hub.publish("/log", {{"level", "info"},
                         {"message", "task " + std::to_string(ctx.id()) + ": trial " +
                                         std::to_string(recorder.trial_id()) + " started (" + req.scenario + ", " +
                                         req.planner + ", seed " + std::to_string(req.seed) + ")"}});

    LiveSink live(hub, *model, ctx.id(), recorder.trial_id(), req.scenario, ctx, req.max_actions, req.step_delay_ms);
    FanoutSink sinks({&recorder, &live});
    EpisodeConfig config;
    config.max_actions = req.max_actions;
    config.recognition_threshold = req.threshold;
    config.stop = Termination().with_cancel(ctx.cancel_token());
    const EpisodeResult r = run_episode(world, *filter, *planner, sinks, presentation, req.seed, config);
    recorder.finish(r);

    const json result = result_to_json(*model, r);
    hub.publish("/plan/trace", {{"task_id", ctx.id()},
                                {"trial_id", recorder.trial_id()},
                                {"scenario", req.scenario},
                                {"step", nullptr},
                                {"result", result}});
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
