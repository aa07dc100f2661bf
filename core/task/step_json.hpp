// The JSON form of a step and of an episode result, shared by the store, the REST API and
// the WebSocket channels so all three show the same names and numbers.
#pragma once
#include <nlohmann/json.hpp>

#include "core/model/object_model.hpp"
#include "core/task/episode.hpp"

namespace aspectlab {

nlohmann::json observation_to_json(const ObjectModel& m, const Observation& z);
// {"objects": {name: p}, "aspects": {name: p}}
nlohmann::json belief_to_json(const ObjectModel& m, const Belief& b);
nlohmann::json step_to_json(const ObjectModel& m, const Step& s);
// {"truth", "recognized", "confidence", "correct", "actions", "stop_reason"}
nlohmann::json result_to_json(const ObjectModel& m, const EpisodeResult& r);

}  // namespace aspectlab
