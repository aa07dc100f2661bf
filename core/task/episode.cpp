#include "core/task/episode.hpp"

#include "core/plan/information.hpp"

namespace aspectlab {

std::string_view to_string(StopReason r) {
  switch (r) {
    case StopReason::Recognized:
      return "recognized";
    case StopReason::GoalReached:
      return "goal_reached";
    case StopReason::BudgetSpent:
      return "budget_spent";
    case StopReason::Cancelled:
      return "cancelled";
    case StopReason::PlannerDone:
      return "planner_done";
    case StopReason::Deadline:
      return "deadline";
  }
  return "?";
}

Step make_step(int index, const BeliefFilter& filter, const World& world) {
  Step s;
  s.index = index;
  s.belief = filter.belief();
  s.pose = filter.pose();
  s.object_entropy_bits = entropy_bits(s.belief.objects());
  s.state_entropy_bits = entropy_bits(Eigen::Map<const Eigen::VectorXd>(s.belief.p().data(), s.belief.p().size()));
  s.true_aspect = world.true_aspect();
  s.world_time_s = world.clock_s();
  return s;
}

EpisodeResult run_episode(World& world, BeliefFilter& filter, Planner& planner, EventSink& sink,
                          const Presentation& presentation, std::uint64_t seed, const EpisodeConfig& config) {
  Rng planner_rng = make_rng(seed, Stream::Planner);
  planner.begin_episode();
  world.reset(presentation, seed);
  filter.seed(stream_seed(seed, Stream::Filter));
  filter.reset();

  Observation z = world.observe();
  bool explained = filter.correct(z);
  Step first = make_step(0, filter, world);
  first.observation = std::move(z);
  first.observation_explained = explained;
  sink.on_step(first);

  EpisodeResult r;
  r.truth = world.true_object();
  auto goal_seen = [&](const Observation& obs) {
    if (!config.goal) return false;
    for (const Reading& x : obs.readings)
      if (x == *config.goal) return true;
    return false;
  };
  r.goal_reached = goal_seen(first.observation);
  // A planner that recognises by its own actions is not stopped by a belief threshold, nor is a goal task.
  const bool by_threshold = !planner.decides_recognition() && !config.goal;
  for (;;) {
    auto [best, p] = filter.belief().best_object();
    r.recognized = best;
    r.confidence = p;
    if (r.goal_reached) {
      r.reason = StopReason::GoalReached;
      break;
    }
    if (by_threshold && p >= config.recognition_threshold) {
      r.reason = StopReason::Recognized;
      break;
    }
    if (r.actions >= config.max_actions) {
      r.reason = StopReason::BudgetSpent;
      break;
    }
    if (const StopCause c = config.stop.check(); c != StopCause::None) {
      r.reason = c == StopCause::Cancelled ? StopReason::Cancelled : StopReason::Deadline;
      break;
    }

    Decision d = planner.select(filter.belief(), planner_rng);
    if (d.done) {  // nothing left to do (the goal program ran, or no plan reaches the goal)
      r.reason = StopReason::PlannerDone;
      break;
    }
    if (d.recognize) {  // the planner names the object (the POMDP's RECOGNIZE action)
      r.recognized = *d.recognize;
      r.confidence = filter.belief().objects()[Eigen::Index(*d.recognize)];
      r.reason = StopReason::Recognized;
      r.named_by_planner = true;
      Step s = make_step(r.actions + 1, filter, world);
      s.recognized = d.recognize;
      s.scores = std::move(d.scores);
      s.extra_scores = std::move(d.extra_scores);
      sink.on_step(s);
      break;
    }
    filter.predict(d.action);
    const Eigen::VectorXd predicted = filter.belief().aspects();
    z = world.execute(d.action);
    explained = filter.correct(z);
    ++r.actions;
    r.sequence.push_back(d.action);

    Step s = make_step(r.actions, filter, world);
    s.action = d.action;
    s.predicted_aspects.assign(predicted.data(), predicted.data() + predicted.size());
    s.scores = std::move(d.scores);
    s.extra_scores = std::move(d.extra_scores);
    s.observation = std::move(z);
    s.observation_explained = explained;
    r.goal_reached = goal_seen(s.observation);
    sink.on_step(s);
  }
  r.decided = r.reason == StopReason::Recognized;
  r.correct = r.decided && r.recognized == r.truth;
  if (config.goal) r.goal_true = r.goal_reached && world.true_state(config.goal->program) == config.goal->gamma;
  return r;
}

}  // namespace aspectlab
