#include "core/skills/hierarchical_program.hpp"

namespace aspectlab::skills {

using control::ControllerState;

std::string ProgramOutcome::trajectory() const {
  std::string t;
  for (const auto& s : stages) t += control::to_char(s.trial.end);
  return t;
}

ProgramOutcome run_program(const std::vector<ProgramStage>& stages, Rng& rng, bool learn) {
  ProgramOutcome out;
  for (const ProgramStage& stage : stages) {
    const SearchTrackTrial t = stage.schema->run_trial(*stage.environment, rng, learn);
    out.stages.push_back({stage.name, t});
    if (t.end != ControllerState::Converged) {
      out.state = t.end == ControllerState::NoReference ? ControllerState::NoReference : ControllerState::Transient;
      return out;
    }
  }
  out.state = stages.empty() ? ControllerState::Unknown : ControllerState::Converged;
  return out;
}

}  // namespace aspectlab::skills
