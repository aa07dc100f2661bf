// The skill of a fixed camera (Sec. 4.4): track-tag, TRACK on a fiducial tag. The camera cannot
// move, so TRACK converges at once when the tag is detected and its reference is missing when
// not: running the program only looks, and its reading is whether AprilTag detects the tag.
#pragma once
#include <vector>

#include "sim/skill_registry.hpp"

namespace aspectlab::sim {

std::vector<SkillKind> camera_skill_kinds();  // track-tag

}  // namespace aspectlab::sim
