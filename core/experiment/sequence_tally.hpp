// How often each whole action sequence was a trial's plan, per object shown: the measure the
// dissertation's figures invite (Figs 4.6/4.7: MI's PULL → ROTATE-X and PULL → ROTATE-Z → PULL →
// ROTATE-Z; Figs 5.2/5.3 and 5.5/5.6: the POMDP policies' runs). A recognising planner's final
// RECOGNIZE is a decision, not an action, and is written as RECOGNIZE-<object> at the end.
#pragma once
#include <cstddef>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/task/episode.hpp"

namespace aspectlab {

class ObjectModel;

class SequenceTally {
 public:
  void add(const EpisodeResult& r);
  // Trials whose whole sequence, written with the model's names ("PULL ROTATE-X"), is `sequence`;
  // of one object shown, or of all.
  int count(const ObjectModel& m, const std::string& sequence) const;
  int count(const ObjectModel& m, const std::string& sequence, std::size_t truth) const;
  // [{"sequence": "PULL ROTATE-X", "object": "box1", "trials": 12}, ...], most frequent first.
  nlohmann::json to_json(const ObjectModel& m) const;
  // Rows of several to_json's (shards of one batch) as one: the same sequence and object added,
  // in to_json's order (most trials first, then by object, then by sequence).
  static nlohmann::json merge_json(const nlohmann::json& rows);

 private:
  struct Key {
    std::size_t truth;
    std::vector<std::size_t> actions;
    std::ptrdiff_t recognized;  // -1: no RECOGNIZE decision
    auto operator<=>(const Key&) const = default;
  };
  static std::string written(const ObjectModel& m, const Key& k);
  std::map<Key, int> counts_;
};

}  // namespace aspectlab
