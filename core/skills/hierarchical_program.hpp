// A hierarchical program (Sec. 2.3.3.2, Fig. 2.2): SEARCHTRACK schemas run one after another,
// each in its own environment, the first establishing what the next one tracks. Its state is
// reported as a controller's is (Eq. 2.4's alphabet), so a planner uses it as one skill:
//   '1' when the last schema tracks, '-' as soon as one is absorbed (nothing trackable after N
//   samples), '0' when one runs out of time, 'X' before it runs.
// REACHGRASP is a visual schema (find the feature and centre it) followed by a force schema at
// the fingertips (close on it until both fingers carry a load).
#pragma once
#include <string>
#include <vector>

#include "core/skills/searchtrack.hpp"

namespace aspectlab::skills {

struct ProgramStage {
  std::string name;
  SearchTrackSchema* schema;
  SearchTrackEnvironment* environment;
};

struct StageOutcome {
  std::string name;
  SearchTrackTrial trial;
};

struct ProgramOutcome {
  control::ControllerState state = control::ControllerState::Unknown;
  std::vector<StageOutcome> stages;  // the stages that ran, in order
  std::string trajectory() const;    // each stage's end state, e.g. "11" or "1-"
};

// `learn`: the schemas go on learning (ε-greedy Q updates, M from each convergence) as they run.
ProgramOutcome run_program(const std::vector<ProgramStage>& stages, Rng& rng, bool learn);

}  // namespace aspectlab::skills
