#include "sim/ubot_skills.hpp"

#include <cmath>
#include <numbers>
#include <optional>

#include "core/control/potential.hpp"
#include "sim/arm_motion.hpp"

namespace aspectlab::sim {
namespace {

using control::ControllerState;

constexpr double kContactLoad = 2.0;  // N, a hand "feels" the box above this
constexpr double kDragSpeed = 0.15;   // m/s

double hand_load(const Rig& rig, std::size_t arm) {
  return rig.world.contact_force(rig.robot.hand_body(arm), rig.object);
}

bool both_hands_loaded(const Rig& rig, double load = kContactLoad) {
  for (std::size_t a = 0; a < rig.robot.arms(); ++a)
    if (hand_load(rig, a) < load) return false;
  return true;
}

// Contact loads flicker as soft contacts make and break: a hand holds a load when it shows one
// in most of the next control periods.
bool both_hands_hold_load(Rig& rig, int periods = 10) {
  std::vector<int> loaded(rig.robot.arms(), 0);
  for (int k = 0; k < periods; ++k) {
    tick(rig);
    for (std::size_t a = 0; a < rig.robot.arms(); ++a) loaded[a] += hand_load(rig, a) >= kContactLoad;
  }
  for (const int n : loaded)
    if (2 * n < periods) return false;
  return true;
}

// A waypoint in front of the box, outside its sides and above it: every approach starts here,
// so no hand sweeps through the box on its way.
MotionEnd go_ready(Rig& rig, std::string& trajectory) {
  const Eigen::AlignedBox3d b = object_bounds(rig);
  const double r = rig.robot.spec().arms.front().hand_radius;
  const double y = b.min().y() - 0.08, z = b.max().z() + 0.15;
  return move_hands(rig, {{b.min().x() - r - 0.08, y, z}, {b.max().x() + r + 0.08, y, z}}, 3.0, trajectory);
}

// Away from the box without sweeping through it: up, back in front of it, then home.
void retreat(Rig& rig, std::string& trajectory) {
  const Eigen::AlignedBox3d b = object_bounds(rig);
  std::vector<Eigen::Vector3d> up;
  for (std::size_t a = 0; a < rig.robot.arms(); ++a) {
    up.push_back(rig.robot.hand(a));
    up.back().z() = std::max(up.back().z(), b.max().z() + 0.15);
  }
  move_hands(rig, up, 1.0, trajectory);
  go_ready(rig, trajectory);
  go_home(rig, trajectory);
}

std::vector<Eigen::Vector3d> side_targets(const Rig& rig, double inset) {
  const Eigen::AlignedBox3d b = object_bounds(rig);
  const double r = rig.robot.spec().arms.front().hand_radius;
  const Eigen::Vector3d c = b.center();
  const double z = std::max(b.min().z() + 0.3 * b.sizes().z(), r + 0.01);  // low: the hands cradle the box
  return {{b.min().x() - r - inset, c.y(), z}, {b.max().x() + r + inset, c.y(), z}};
}

// The squeeze's reference: the box's sides inside both arms' workspaces. The arm that cannot
// reach, when one cannot.
std::optional<std::size_t> arm_out_of_reach(const Rig& rig) {
  const std::vector<Eigen::Vector3d> squeeze = side_targets(rig, -0.03);
  for (std::size_t a = 0; a < squeeze.size(); ++a)
    if (!in_workspace(rig, a, squeeze[a])) return a;
  return std::nullopt;
}

// GRASP's approach and squeeze; the hands stay on the box. Returns the state it ended in.
ControllerState grasp(Rig& rig, SkillResult& out) {
  if (const auto arm = arm_out_of_reach(rig)) {
    out.reason = "the box's sides are outside the " + rig.robot.spec().arms[*arm].name + " arm's workspace";
    return ControllerState::NoReference;
  }
  const std::vector<Eigen::Vector3d> squeeze = side_targets(rig, -0.03);
  if (go_ready(rig, out.trajectory) == MotionEnd::TimedOut ||
      move_hands(rig, side_targets(rig, 0.05), 3.0, out.trajectory) == MotionEnd::TimedOut) {
    out.reason = "could not reach the pre-grasp";
    return ControllerState::Transient;
  }
  move_hands(
      rig, squeeze, 1.5, out.trajectory, [&] { return both_hands_loaded(rig); }, kDragSpeed);
  if (!both_hands_hold_load(rig)) {
    out.reason = "no contact load on both hands (left " + std::to_string(hand_load(rig, 0)) + " N, right " +
                 std::to_string(hand_load(rig, 1)) + " N)";
    return ControllerState::NoReference;
  }
  out.reason = "both hands loaded (" + std::to_string(int(hand_load(rig, 0))) + " N, " +
               std::to_string(int(hand_load(rig, 1))) + " N)";
  return ControllerState::Converged;
}

void release_grasp(Rig& rig, SkillResult& out) {
  move_hands(rig, side_targets(rig, 0.06), 1.0, out.trajectory);
  retreat(rig, out.trajectory);
}

SkillResult run_grasp(Rig& rig) {
  SkillResult out;
  out.state = grasp(rig, out);
  if (out.state != ControllerState::NoReference || !out.trajectory.empty()) release_grasp(rig, out);
  return out;
}

// Where PULL brings a box: the centre of the scene's "near" region, else 30 cm nearer.
double pull_goal_y(const Rig& rig, const Eigen::AlignedBox3d& b) {
  const auto near = rig.scene.placement.regions.find("near");
  return near != rig.scene.placement.regions.end() ? 0.5 * (near->second.y[0] + near->second.y[1])
                                                   : b.center().y() - 0.3;
}

SkillResult run_pull(Rig& rig) {
  SkillResult out;
  const Eigen::AlignedBox3d start = object_bounds(rig);
  const double goal_y = pull_goal_y(rig, start);
  const double asked = std::max(0.0, start.center().y() - goal_y);
  bool touched = false, timed_out = false;
  // Up to three strokes: press on the top behind the front edge (so the drag's torque never tips
  // the box toward the robot), draw back while pressing (friction at the hands drags the box),
  // lift off before a hand slides over the front edge, and press again for what remains.
  for (int stroke = 0; stroke < 3; ++stroke) {
    const Eigen::AlignedBox3d b = object_bounds(rig);
    const double remaining = goal_y - b.center().y();
    if (stroke > 0 && remaining > -0.03) break;
    const double cx = b.center().x(), y_grip = b.center().y() - 0.04, top = b.max().z();
    const std::vector<Eigen::Vector3d> over{{cx - 0.05, y_grip, top + 0.12}, {cx + 0.05, y_grip, top + 0.12}};
    const std::vector<Eigen::Vector3d> press{{cx - 0.05, y_grip, top - 0.04}, {cx + 0.05, y_grip, top - 0.04}};
    for (std::size_t a = 0; a < press.size(); ++a)
      if (!in_workspace(rig, a, press[a])) {
        if (stroke == 0) {
          out.state = ControllerState::NoReference;
          out.reason = "the box's top is outside the " + rig.robot.spec().arms[a].name + " arm's workspace";
          return out;
        }
        timed_out = true;
      }
    if (timed_out) break;
    if ((stroke == 0 && go_ready(rig, out.trajectory) == MotionEnd::TimedOut) ||
        move_hands(rig, over, 3.0, out.trajectory) == MotionEnd::TimedOut) {
      timed_out = true;
      break;
    }
    move_hands(
        rig, press, 1.5, out.trajectory, [&] { return both_hands_loaded(rig, 3 * kContactLoad); }, kDragSpeed);
    if (!both_hands_hold_load(rig)) break;
    touched = true;
    std::vector<Eigen::Vector3d> drawn;
    for (std::size_t a = 0; a < rig.robot.arms(); ++a)
      drawn.push_back({press[a].x(), press[a].y() + std::min(0.0, remaining), press[a].z()});
    const auto near_front_edge = [&] {
      const double front = object_bounds(rig).min().y();
      for (std::size_t a = 0; a < rig.robot.arms(); ++a)
        if (rig.robot.hand(a).y() < front + 0.03) return true;
      return false;
    };
    if (remaining < 0 &&
        move_hands(rig, drawn, 4.0, out.trajectory, near_front_edge, kDragSpeed) == MotionEnd::TimedOut)
      timed_out = true;
    // Unload straight up first (a turning pad under load would drag the box along), then away.
    std::vector<Eigen::Vector3d> lift, off;
    for (std::size_t a = 0; a < rig.robot.arms(); ++a) {
      lift.push_back(rig.robot.hand(a) + Eigen::Vector3d(0, 0, 0.04));
      off.push_back(lift.back() + Eigen::Vector3d(0, -0.05, 0.1));
    }
    move_hands(rig, lift, 1.0, out.trajectory, {}, kDragSpeed);
    move_hands(rig, off, 1.0, out.trajectory);
    if (timed_out) break;
  }
  retreat(rig, out.trajectory);
  settle(rig);
  // The world decides: contact was made and the box came most of the way asked.
  const double moved = start.center().y() - object_bounds(rig).center().y();
  const double off_goal = std::abs(object_bounds(rig).center().y() - goal_y);
  const bool came = asked < 0.03 || moved >= 0.6 * asked || off_goal < 0.05;
  if (!touched) {
    out.state = timed_out ? ControllerState::Transient : ControllerState::NoReference;
    out.reason = timed_out ? "could not reach over the box" : "no contact on the box's top";
  } else {
    out.state = came && !timed_out ? ControllerState::Converged : ControllerState::Transient;
    out.reason = "box drawn " + std::to_string(int(std::lround(moved * 100))) + " cm toward the robot (asked " +
                 std::to_string(int(std::lround(asked * 100))) + " cm)";
  }
  return out;
}

// The angle of `R` about `axis` (R assumed to be a rotation about it).
double angle_about(const Eigen::Matrix3d& R, const Eigen::Vector3d& axis) {
  const Eigen::AngleAxisd aa(R);
  return aa.angle() * (aa.axis().dot(axis) >= 0 ? 1.0 : -1.0);
}

// A quarter turn about `axis` through the box's far edge parallel to it (the far top edge for x,
// the far left edge for z), not through its centre: the box ends one depth farther from the robot,
// as a box tumbled or pivoted by hands in front of it does (and may leave their reach).
Eigen::Vector3d far_edge_pivot(const Eigen::AlignedBox3d& b, const Eigen::Vector3d& axis) {
  const Eigen::Matrix3d R = Eigen::AngleAxisd(std::numbers::pi / 2, axis).toRotationMatrix();
  Eigen::Vector3d shift(0, b.sizes().y(), 0);  // away from the robot (+y), by the box's depth
  shift -= shift.dot(axis) * axis;             // a turn moves nothing along its own axis
  // (R - I)(c - q) = shift, with c - q across the axis: R - I + a·aᵀ is invertible.
  const Eigen::Vector3d r = (R - Eigen::Matrix3d::Identity() + axis * axis.transpose()).inverse() * shift;
  return b.center() - r;
}

SkillResult run_rotate(Rig& rig, const Eigen::Vector3d& axis) {
  SkillResult out;
  const ControllerState g = grasp(rig, out);
  if (g != ControllerState::Converged) {
    out.state = g;
    out.reason = "no grasp: " + out.reason;
    if (!out.trajectory.empty()) release_grasp(rig, out);
    return out;
  }
  release_grasp(rig, out);  // the arms go home: the box leaves their reach as it turns
  const Eigen::Isometry3d start = rig.world.pose(rig.object);
  const Eigen::Vector3d centre = object_bounds(rig).center();
  const Eigen::Vector3d pivot = far_edge_pivot(object_bounds(rig), axis);
  Part tiny;
  tiny.size = {0.02, 0.02, 0.02};
  Eigen::Isometry3d at = Eigen::Isometry3d::Identity();
  at.translation() = centre;
  const int carrier = rig.world.add_body({tiny}, at, {0, false, false});
  rig.world.set_kinematic(carrier, true);
  const int grip = rig.world.add_fixed(carrier, rig.object);
  const auto move_for = [&](const Eigen::Vector3d& v, const Eigen::Vector3d& w, double seconds) {
    for (double t = 0; t < seconds; t += kControlPeriod) {
      rig.world.set_velocity(carrier, v, w);
      tick(rig);
    }
  };
  // Lift clear of the table, high enough that the box's corners clear it as it swings about the
  // pivot (a cube's diagonal dips 0.2 of a side below its centre's start).
  move_for({0, 0, 0.15}, Eigen::Vector3d::Zero(), 0.7);
  const Eigen::Vector3d lifted_pivot = pivot + (rig.world.pose(carrier).translation() - centre);
  // Turn under the angle potential φ = ½(θ - π/2)² (σ = θ, one motor: the carrier's rotation).
  const control::Controller turn(control::configuration(Eigen::VectorXd::Constant(1, std::numbers::pi / 2)), "theta",
                                 {0}, 0.08);
  control::StateClassifier state(1e-3, 5);
  const double turn_start = rig.world.time();
  for (;;) {
    const Eigen::Matrix3d R = rig.world.pose(carrier).linear();
    const control::Feedback theta{Eigen::VectorXd::Constant(1, angle_about(R, axis)), Eigen::MatrixXd::Identity(1, 1)};
    const auto t = turn.evaluate(theta);
    const double rate = std::clamp(t->du(0) / kControlPeriod, -3.0, 3.0);
    // About the pivot: the carrier's centre moves as a point of the turning box, ω × (p - q).
    const Eigen::Vector3d w = axis * rate;
    rig.world.set_velocity(carrier, w.cross(rig.world.pose(carrier).translation() - lifted_pivot), w);
    tick(rig);
    const ControllerState p = state.update(t->phi, rig.world.time());
    out.trajectory += control::to_char(p);
    if ((p == ControllerState::Converged && t->phi < 1e-3) || rig.world.time() - turn_start > 3.0) break;
  }
  for (double t = 0; t < 2.0 && object_bounds(rig).min().z() > 0.004; t += kControlPeriod) {
    rig.world.set_velocity(carrier, {0, 0, -0.15}, Eigen::Vector3d::Zero());
    tick(rig);
  }
  rig.world.set_velocity(carrier, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
  rig.world.remove_joint(grip);
  Eigen::Isometry3d parked = Eigen::Isometry3d::Identity();
  parked.translation() = Eigen::Vector3d(0, 0, -1.5);
  rig.world.set_pose(carrier, parked);
  go_home(rig, out.trajectory);  // the arms sagged while the carrier turned the box
  settle(rig);
  // Did the box turn a quarter about the axis? The world's pose says, not the carrier's command.
  const Eigen::Matrix3d expected = Eigen::AngleAxisd(std::numbers::pi / 2, axis) * start.linear();
  const double error = Eigen::AngleAxisd(rig.world.pose(rig.object).linear() * expected.transpose()).angle();
  out.state = error < 25 * std::numbers::pi / 180 ? ControllerState::Converged : ControllerState::Transient;
  out.reason = "box turned; " + std::to_string(int(std::lround(error * 180 / std::numbers::pi))) +
               " degrees from a quarter turn";
  // The reading is taken where the run leaves the box (Eq. 3.1 after the run, as every reading
  // is): pushed out of the arms' reach, the turn has no reference left.
  if (const auto arm = arm_out_of_reach(rig)) {
    out.state = ControllerState::NoReference;
    out.reason += "; now outside the " + rig.robot.spec().arms[*arm].name + " arm's workspace";
  }
  return out;
}

}  // namespace

std::vector<SkillKind> ubot_skill_kinds() {
  std::vector<SkillKind> k;
  k.push_back({"press-and-draw",
               "press on the box's top with both hands and draw it toward the robot by friction",
               ProgramKind::Manual,
               {},
               [](const ProgramSpec&, SkillContext& c) { return timed(c.rig, [&] { return run_pull(c.rig); }); },
               {},
               {}});
  k.push_back({"reachable-two-handed",
               "the squeeze's reference: '+' when a tag of the box is in view and its sides lie in both arms' "
               "workspaces, as squeeze-two-handed would find it before moving",
               ProgramKind::Visual,
               {},
               {},  // nothing moves: the program is its reading
               [](const ProgramSpec&, const Percept& seen, const Rig& rig) {
                 return !seen.tags.empty() && !arm_out_of_reach(rig) ? Gamma::Plus : Gamma::Minus;
               },
               {}});
  k.push_back({"squeeze-two-handed",
               "reach to both sides of the box and squeeze until both hands feel a load",
               ProgramKind::Manual,
               {},
               [](const ProgramSpec&, SkillContext& c) { return timed(c.rig, [&] { return run_grasp(c.rig); }); },
               {},
               {}});
  k.push_back(
      {"rotate-two-handed",
       "grasp the box and turn it 90 degrees counterclockwise about a world axis",
       ProgramKind::Manual,
       {SkillArgument::Axis},
       [](const ProgramSpec& p, SkillContext& c) { return timed(c.rig, [&] { return run_rotate(c.rig, p.axis); }); },
       {},
       {}});
  return k;
}

}  // namespace aspectlab::sim
