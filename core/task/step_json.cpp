#include "core/task/step_json.hpp"

#include <cmath>

namespace aspectlab {

using nlohmann::json;

json observation_to_json(const ObjectModel& m, const Observation& z) {
  json j = json::object();
  for (const Reading& r : z.readings) j[m.programs[r.program].name] = std::string(1, to_char(r.gamma));
  return j;
}

json belief_to_json(const ObjectModel& m, const Belief& b) {
  json objects = json::object(), aspects = json::object();
  const Eigen::VectorXd po = b.objects(), px = b.aspects();
  for (std::size_t o = 0; o < m.num_objects(); ++o) objects[m.objects[o].name] = po[Eigen::Index(o)];
  for (std::size_t x = 0; x < m.num_aspects(); ++x) aspects[m.aspects[x].name] = px[Eigen::Index(x)];
  return {{"objects", objects}, {"aspects", aspects}};
}

json step_to_json(const ObjectModel& m, const Step& s) {
  json scores = json::object();
  for (std::size_t a = 0; a < s.scores.size(); ++a)
    scores[m.programs[a].name] = std::isfinite(s.scores[a]) ? json(s.scores[a]) : json(nullptr);
  for (const auto& [name, v] : s.extra_scores) scores[name] = std::isfinite(v) ? json(v) : json(nullptr);
  json action = nullptr;
  if (s.action) action = m.programs[*s.action].name;
  if (s.recognized) action = "RECOGNIZE-" + m.objects[*s.recognized].name;
  json j = {{"index", s.index},
            {"action", action},
            {"scores", scores},
            {"observation", observation_to_json(m, s.observation)},
            {"observation_explained", s.observation_explained},
            {"belief", belief_to_json(m, s.belief)},
            {"entropy", {{"object_bits", s.object_entropy_bits}, {"state_bits", s.state_entropy_bits}}},
            {"true_aspect", s.true_aspect}};
  // Only where the world measures position and the filter tracks it.
  if (s.observation.object_xy) j["measured_xy"] = *s.observation.object_xy;
  if (s.pose) j["pose"] = {{"mean_xy", s.pose->mean}, {"sd_xy", s.pose->sd}};
  if (!s.predicted_aspects.empty()) {
    json predicted = json::object();
    for (std::size_t x = 0; x < m.num_aspects() && x < s.predicted_aspects.size(); ++x)
      predicted[m.aspects[x].name] = s.predicted_aspects[x];
    j["predicted_aspects"] = std::move(predicted);
  }
  if (s.world_time_s) j["world_time_s"] = *s.world_time_s;
  return j;
}

json result_to_json(const ObjectModel& m, const EpisodeResult& r) {
  return {{"truth", m.objects[r.truth].name},
          {"recognized", m.objects[r.recognized].name},
          {"confidence", r.confidence},
          {"decided", r.decided},
          {"correct", r.correct},
          {"actions", r.actions},
          {"goal_reached", r.goal_reached},
          {"goal_true", r.goal_true},
          {"stop_reason", to_string(r.reason)}};
}

}  // namespace aspectlab
