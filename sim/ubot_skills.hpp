// The uBot scenario's manual skills (Sec. 4.4), as control programs run in the physics world
// with the robot's arms driven by control-basis controllers (sim/arm_motion). Each is a
// registered skill kind (sim/skill_registry.hpp); the two-boxes scene binds PULL, GRASP,
// ROTATE-X and ROTATE-Z to them:
//   press-and-draw      reach over the box, press on its top until both hands feel a contact
//                       load, and draw the hands toward the robot still pressing: friction at
//                       the hands drags the box.
//   squeeze-two-handed  reach to both sides of the box and squeeze until both hands feel a load.
//   reachable-two-handed  (visual, read at every observation) the squeeze's reference: a tag of
//                       the box in view and its sides inside both arms' workspaces.
//   rotate-two-handed   grasp, then turn the box 90 degrees counterclockwise about a world axis
//                       (the scene's "axis": ROTATE-X about x, ROTATE-Z about z) running along
//                       the box's far edge, so the box ends one depth farther from the robot, as
//                       a box tumbled or pivoted by hands in front of it does, and reads '-' when
//                       that takes the box out of reach (its reference is gone). The turn is
//                       applied by a kinematic carrier gripping the box (lift, turn under an
//                       angle potential, lower, release) in place of a whole-arm manipulation
//                       plan; the box then settles under physics.
// A reference outside an arm's workspace (the box out of reach) ends in '-' without moving; a
// skill ends in '1' only when the world shows its effect (both contacts loaded, the box moved or
// turned) and its reference is still there, '0' when it ran out of time.
#pragma once
#include <functional>
#include <string>
#include <vector>

#include "sim/arm_motion.hpp"
#include "sim/skill.hpp"
#include "sim/skill_registry.hpp"

namespace aspectlab::sim {

// press-and-draw, reachable-two-handed, squeeze-two-handed and rotate-two-handed.
std::vector<SkillKind> ubot_skill_kinds();

}  // namespace aspectlab::sim
