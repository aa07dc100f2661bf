#include "sim/camera_skills.hpp"

#include "sim/visibility.hpp"

namespace aspectlab::sim {

std::vector<SkillKind> camera_skill_kinds() {
  SkillKind track_tag{"track-tag",
                      "a fixed camera's TRACK on a fiducial tag: '1' when AprilTag detects it, '-' when not",
                      ProgramKind::Visual,
                      {SkillArgument::Tag},
                      {},  // nothing moves: the program is its reading
                      [](const ProgramSpec& p, const Percept& seen, const Rig&) {
                        return seen.sees_tag(p.tag) ? Gamma::Plus : Gamma::Minus;
                      },
                      [](const ProgramSpec& p, const SkillTruth& t) {
                        for (const auto& v : tag_visibility(t.camera, t.object, t.pose))
                          if (v.id == p.tag && v.seen) return Gamma::Plus;
                        return Gamma::Minus;
                      }};
  SkillKind track_blob{"track-blob",
                       "the feature's largest blob, if its eccentricity and area are the program's: '+'",
                       ProgramKind::Visual,
                       {SkillArgument::Feature, SkillArgument::BlobShape},
                       {},
                       [](const ProgramSpec& p, const Percept& seen, const Rig&) {
                         const HueBlob* b = seen.largest_blob(p.feature);
                         return b && b->eccentricity >= p.eccentricity[0] && b->eccentricity <= p.eccentricity[1] &&
                                        b->area_px >= p.min_area_px
                                    ? Gamma::Plus
                                    : Gamma::Minus;
                       },
                       {}};  // no truth but what perception sees: a blob's shape is the image's
  return {track_tag, track_blob};
}

}  // namespace aspectlab::sim
