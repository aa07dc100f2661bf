// Visual skills that only look (no head to move):
//   track-tag    a fixed camera's TRACK on a fiducial tag (Sec. 4.4): it converges at once when
//                the tag is detected, and its reference is missing when not.
//   track-blob   a blob of a kind (Sec. 3.3.1: "colour features as well as blobs of various
//                eccentricities"): '+' when the feature's largest blob has an eccentricity in the
//                program's range and at least its area in pixels.
// Running such a program only looks; it ends in the state its reading shows.
#pragma once
#include <vector>

#include "sim/skill_registry.hpp"

namespace aspectlab::sim {

std::vector<SkillKind> camera_skill_kinds();  // track-tag, track-blob

}  // namespace aspectlab::sim
