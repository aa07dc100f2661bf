// A model small enough to compute by hand, shared by the core tests.
//   programs: SEE (visual), PUSH (manual)
//   aspects:  x0: p(SEE+)=0.9, p(PUSH+)=0.5     x1: p(SEE+)=0.2, p(PUSH+)=0.5
//   objects:  A: prior x0 1;            PUSH: x0 -> {x0 0.4, x1 0.6}
//             B: prior x0 0.5, x1 0.5;  PUSH: x1 -> {x0 1}
#pragma once
#include <nlohmann/json.hpp>

#include "core/model/model_json.hpp"

namespace aspectlab::testing {

inline nlohmann::json tiny_model_json() {
  return nlohmann::json::parse(R"({
    "format": "aspectlab.model/1",
    "name": "tiny",
    "programs": [{"name": "SEE", "kind": "visual"}, {"name": "PUSH", "kind": "manual"}],
    "aspects": [
      {"name": "x0", "p_plus": {"SEE": 0.9, "PUSH": 0.5}},
      {"name": "x1", "p_plus": {"SEE": 0.2, "PUSH": 0.5}}
    ],
    "objects": [
      {"name": "A", "prior": {"x0": 1.0}, "transitions": {"PUSH": {"x0": {"x0": 0.4, "x1": 0.6}}}},
      {"name": "B", "prior": {"x0": 0.5, "x1": 0.5}, "transitions": {"PUSH": {"x1": {"x0": 1.0}}}}
    ]
  })");
}

inline ObjectModel tiny_model() { return model_from_json(tiny_model_json(), "tiny"); }

// Two objects that look alike until PROBE, a manual program, is run: only PROBE informs
// (0.95 against 0.05); WAVE tells nothing.
inline ObjectModel probe_model() {
  return model_from_json(nlohmann::json::parse(R"({
    "format": "aspectlab.model/1", "name": "probe",
    "programs": [{"name": "LOOK", "kind": "visual"}, {"name": "PROBE", "kind": "manual"}, {"name": "WAVE", "kind": "manual"}],
    "aspects": [{"name": "a", "p_plus": {"LOOK": 0.9, "PROBE": 0.95, "WAVE": 0.5}},
                {"name": "b", "p_plus": {"LOOK": 0.9, "PROBE": 0.05, "WAVE": 0.5}}],
    "objects": [{"name": "one", "prior": {"a": 1}}, {"name": "two", "prior": {"b": 1}}]
  })"),
                         "probe");
}

inline std::string source_path(const std::string& rel) { return std::string(ASPECTLAB_SOURCE_DIR) + "/" + rel; }

}  // namespace aspectlab::testing
