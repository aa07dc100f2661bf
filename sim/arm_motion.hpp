// Motion primitives shared by every robot's skills: the world a skill acts in (Rig), the control
// period, and hands driven to targets by control-basis controllers — one Cartesian position
// potential per hand (disjoint τ), joint limits subject to them and a posture potential subject
// to all (Eq. 2.3, n-fold) — with the references moving along straight lines; homing under a
// configuration potential; waiting for the object to come to rest.
#pragma once
#include <Eigen/Geometry>
#include <functional>
#include <string>
#include <vector>

#include "sim/physics_world.hpp"
#include "sim/robot.hpp"
#include "sim/scene.hpp"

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

constexpr double kControlPeriod = 0.01;  // s: controllers at 100 Hz over 500 Hz physics
constexpr double kHandSpeed = 0.6;       // m/s along a reference path

enum class MotionEnd { Converged, Stopped, TimedOut };

void tick(Rig& rig);  // one control period of physics
Eigen::AlignedBox3d object_bounds(const Rig& rig);
// Within the part of the arm's reach it can act in: outside, a reference is missing ('-').
bool in_workspace(const Rig& rig, std::size_t arm, const Eigen::Vector3d& target);

// Ends when the summed φ is quiescent (|φ̇| <= ε, Eq. 2.4) after the references arrived, when
// `stop` holds, or when time runs out. The state after each period goes onto `trajectory`.
MotionEnd move_hands(Rig& rig, const std::vector<Eigen::Vector3d>& targets, double timeout_s, std::string& trajectory,
                     const std::function<bool()>& stop = {}, double speed = kHandSpeed);
void go_home(Rig& rig, std::string& trajectory, double timeout_s = 2.0);
// Steps until the object rests (or `max_s` passes); true if it came to rest.
bool settle(Rig& rig, double max_s = 2.0);

}  // namespace aspectlab::sim
