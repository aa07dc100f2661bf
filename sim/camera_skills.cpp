#include "sim/camera_skills.hpp"

#include "sim/visibility.hpp"

namespace aspectlab::sim {

std::vector<SkillKind> camera_skill_kinds() {
  SkillKind track_tag{
      "track-tag",
      "a fixed camera's TRACK on a fiducial tag: '1' when AprilTag detects it, '-' when not",
      ProgramKind::Visual,
      {SkillArgument::Tag},
      {},  // nothing moves: the program is its reading
      [](const ProgramSpec& p, const Percept& seen) { return seen.sees_tag(p.tag) ? Gamma::Plus : Gamma::Minus; },
      [](const ProgramSpec& p, const SkillTruth& t) {
        for (const auto& v : tag_visibility(t.camera, t.object, t.pose))
          if (v.id == p.tag && v.seen) return Gamma::Plus;
        return Gamma::Minus;
      }};
  return {track_tag};
}

}  // namespace aspectlab::sim
