#include "core/task/atg_task.hpp"

#include "core/plan/atg_planner.hpp"
#include "core/task/episode.hpp"

namespace aspectlab {
namespace {

std::size_t most_probable_aspect(const BeliefFilter& f) {
  Eigen::Index x = 0;
  f.belief().aspects().maxCoeff(&x);
  return std::size_t(x);
}

}  // namespace

AtgTaskResult run_atg_task(World& world, BeliefFilter& filter, const ObjectModel& model, const Atg& atg,
                           std::size_t goal_program, EventSink& sink, int max_actions) {
  AtgTaskResult out;
  filter.reset();
  filter.correct(world.observe());
  Step first = make_step(0, filter, world);
  sink.on_step(first);
  int index = 0;
  const auto act = [&](std::size_t action) {
    out.believed.push_back(model.aspects[most_probable_aspect(filter)].name);
    out.executed.push_back(action);
    filter.predict(action);
    const Observation z = world.execute(action);
    const bool explained = filter.correct(z);
    Step s = make_step(++index, filter, world);
    s.action = action;
    s.observation = z;
    s.observation_explained = explained;
    sink.on_step(s);
    return z;
  };
  const auto affords = [&](std::size_t x) { return model.aspects[x].p_plus[goal_program] >= 0.5; };
  const AtgRun run = run_atg_plan(
      atg, most_probable_aspect(filter), affords,
      [&](std::size_t a) {
        act(a);
        return most_probable_aspect(filter);
      },
      max_actions - 1);
  out.replans = run.replans;
  if (!run.reached) return out;
  const Observation z = act(goal_program);
  for (const Reading& r : z.readings)
    if (r.program == goal_program) out.goal_observed = r.gamma == Gamma::Plus;
  const auto truth = world.true_state(goal_program);
  out.goal_true = truth ? *truth == Gamma::Plus : out.goal_observed;
  return out;
}

}  // namespace aspectlab
