#include "sim/arm_motion.hpp"

#include <algorithm>
#include <cmath>

#include "core/control/controller_state.hpp"
#include "core/control/potential.hpp"

namespace aspectlab::sim {

using control::ControllerState;

namespace {

constexpr double kWorkspace = 0.95;       // the part of an arm's reach it can act in
constexpr double kPhiRateEpsilon = 1e-3;  // |φ̇| below which a reach has converged (m²/s)
constexpr double kReachGain = 0.25, kLimitGain = 0.05, kPostureGain = 0.02, kHomeGain = 0.2;

int steps_per_period(const Rig& rig) { return std::max(1, int(std::lround(kControlPeriod / rig.world.step_s()))); }

}  // namespace

void tick(Rig& rig) {
  rig.world.step(steps_per_period(rig));
  if (rig.on_tick) rig.on_tick();
}

Eigen::AlignedBox3d object_bounds(const Rig& rig) {
  return world_bounds(rig.object_spec.parts, rig.world.pose(rig.object));
}

bool in_workspace(const Rig& rig, std::size_t arm, const Eigen::Vector3d& target) {
  return (target - rig.robot.shoulder(arm)).norm() <= kWorkspace * rig.robot.reach(arm);
}

MotionEnd move_hands(Rig& rig, const std::vector<Eigen::Vector3d>& targets, double timeout_s, std::string& trajectory,
                     const std::function<bool()>& stop, double speed) {
  Robot& robot = rig.robot;
  std::vector<int> all;
  std::vector<Eigen::Vector3d> from;
  double path = 0;
  for (std::size_t a = 0; a < targets.size(); ++a) {
    for (const int m : robot.motors_of(a)) all.push_back(m);
    from.push_back(robot.hand(a));
    path = std::max(path, (targets[a] - from.back()).norm());
  }
  const control::Controller limits(control::joint_limits(robot.lower_limits(), robot.upper_limits()), "q", all,
                                   kLimitGain);
  const control::Controller posture(control::configuration(robot.home()), "q", all, kPostureGain);
  control::StateClassifier state(kPhiRateEpsilon, 5);
  const double start = rig.world.time();
  for (;;) {
    const double along = path > 0 ? std::min(1.0, (rig.world.time() - start + kControlPeriod) * speed / path) : 1.0;
    std::vector<control::ControlTerm> terms;
    double phi = 0;
    for (std::size_t a = 0; a < targets.size(); ++a) {
      const control::Controller reach(control::cartesian_position(from[a] + along * (targets[a] - from[a])),
                                      "hand:" + robot.spec().arms[a].name, robot.motors_of(a), kReachGain);
      terms.push_back(*reach.evaluate(robot.hand_feedback(a)));
      phi += terms.back().phi;
    }
    // posture ◁ limits ◁ (hands): the arms stay near home where the task leaves them free.
    terms.push_back(*limits.evaluate(robot.joint_feedback()));
    terms.push_back(*posture.evaluate(robot.joint_feedback()));
    robot.command(control::subject_to(terms), kControlPeriod);
    tick(rig);
    const ControllerState p = state.update(phi, rig.world.time());
    trajectory += control::to_char(p);
    if (stop && stop()) return MotionEnd::Stopped;
    if (p == ControllerState::Converged && along >= 1.0) return MotionEnd::Converged;
    if (rig.world.time() - start > timeout_s) return MotionEnd::TimedOut;
  }
}

void go_home(Rig& rig, std::string& trajectory, double timeout_s) {
  Robot& robot = rig.robot;
  std::vector<int> all(robot.motors());
  for (std::size_t i = 0; i < all.size(); ++i) all[i] = int(i);
  const control::Controller home(control::configuration(robot.home()), "q", all, kHomeGain);
  control::StateClassifier state(1e-3, 5);
  const double start = rig.world.time();
  while (rig.world.time() - start < timeout_s) {
    const auto t = home.evaluate(robot.joint_feedback());
    robot.command(t->du, kControlPeriod);
    tick(rig);
    const ControllerState p = state.update(t->phi, rig.world.time());
    trajectory += control::to_char(p);
    if (p == ControllerState::Converged && t->phi < 1e-3) break;
  }
  robot.hold();
}

bool settle(Rig& rig, double max_s) {
  const double start = rig.world.time();
  int quiet = 0;
  while (rig.world.time() - start < max_s) {
    tick(rig);
    quiet = rig.world.speed(rig.object) < 2e-3 && rig.world.angular_velocity(rig.object).norm() < 2e-2 ? quiet + 1 : 0;
    if (quiet >= 5) return true;
  }
  return false;
}

}  // namespace aspectlab::sim
