// The uBot scenario's manual skills (Sec. 4.4), as control programs run in the physics world
// with the robot's arms driven by control-basis controllers (each hand a Cartesian position
// potential, joint limits in their null space, Eq. 2.3; homing a configuration potential):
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

#include "sim/physics_world.hpp"
#include "sim/robot.hpp"
#include "sim/scene.hpp"
#include "sim/skill.hpp"

namespace aspectlab::sim {

// The world a skill acts in. `on_tick` runs after every control period (for camera frames).
struct Rig {
  const Scene& scene;
  PhysicsWorld& world;
  Robot& robot;
  int object = 0;
  const ObjectSpec& object_spec;
  std::function<void()> on_tick;
};

const std::vector<std::string>& ubot_manual_skills();  // PULL, GRASP, ROTATE-X, ROTATE-Z
SkillResult run_ubot_skill(const std::string& name, Rig& rig);

// Steps until the object rests (or `max_s` passes); true if it came to rest.
bool settle(Rig& rig, double max_s = 2.0);

}  // namespace aspectlab::sim
