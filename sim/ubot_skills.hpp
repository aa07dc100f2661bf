// The uBot scenario's manual skills (Sec. 4.4), as control programs run in the physics world
// with the robot's arms driven by control-basis controllers (sim/arm_motion):
//   PULL      reach over the box, press on its top until both hands feel a contact load, and draw
//             the hands toward the robot still pressing: friction at the hands drags the box.
//   GRASP     reach to both sides of the box and squeeze until both hands feel a load.
//   ROTATE-X  grasp, then turn the box 90 degrees counterclockwise about the world X axis;
//   ROTATE-Z  the same about the world Z axis. The two-handed turn is applied by a kinematic
//             carrier gripping the box (lift, turn under an angle potential, lower, release) in
//             place of a whole-arm manipulation plan; the box then settles under physics.
// A reference outside an arm's workspace (the box out of reach) ends in '-' without moving; a
// skill ends in '1' only when the world shows its effect (both contacts loaded, the box moved or
// turned), '0' when it ran out of time.
#pragma once
#include <functional>
#include <string>
#include <vector>

#include "sim/arm_motion.hpp"
#include "sim/skill.hpp"

namespace aspectlab::sim {

const std::vector<std::string>& ubot_manual_skills();  // PULL, GRASP, ROTATE-X, ROTATE-Z
SkillResult run_ubot_skill(const std::string& name, Rig& rig);

}  // namespace aspectlab::sim
