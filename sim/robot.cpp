#include "sim/robot.hpp"

#include <algorithm>

namespace aspectlab::sim {
namespace {

Eigen::Isometry3d rotation_about(const Eigen::Vector3d& point, const Eigen::Vector3d& axis, double angle) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translate(point);
  T.rotate(Eigen::AngleAxisd(angle, axis.normalized()));
  T.translate(-point);
  return T;
}

// A rotation taking +y onto `d`.
Eigen::Matrix3d y_onto(const Eigen::Vector3d& d) {
  return Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitY(), d.normalized()).toRotationMatrix();
}

}  // namespace

Robot::Robot(PhysicsWorld& world, const RobotSpec& spec, int group) : world_(world), spec_(spec) {
  std::vector<double> lo, hi, home;
  for (const auto& a : spec_.arms)
    for (const auto& j : a.joints) {
      lo.push_back(j.limits[0]);
      hi.push_back(j.limits[1]);
      home.push_back(j.home);
    }
  lower_ = Eigen::Map<Eigen::VectorXd>(lo.data(), Eigen::Index(lo.size()));
  upper_ = Eigen::Map<Eigen::VectorXd>(hi.data(), Eigen::Index(hi.size()));
  home_ = Eigen::Map<Eigen::VectorXd>(home.data(), Eigen::Index(home.size()));
  const BodyOptions options{group, false};
  for (const ArmSpec& arm : spec_.arms) {
    // Place the links at the home configuration by forward kinematics over the zero configuration.
    Eigen::Isometry3d G = Eigen::Isometry3d::Identity();
    Eigen::Vector3d anchor = arm.base;
    std::vector<int> bodies;
    for (std::size_t i = 0; i < arm.links.size(); ++i) {
      const JointSpec& j = arm.joints[i];
      const LinkSpec& l = arm.links[i];
      const Eigen::Vector3d world_anchor = G * anchor;
      const Eigen::Vector3d world_axis = G.linear() * j.axis;
      G = G * rotation_about(anchor, j.axis, j.home);
      Part link;
      link.size = {l.width, std::max(l.length, l.width), l.width};
      link.offset.linear() = y_onto(l.direction);
      link.offset.translation() = anchor + l.direction * (l.length / 2);
      link.mass = l.mass;
      link.friction = 0.3;
      link.colour = spec_.colour;
      std::vector<Part> parts{link};
      if (i + 1 == arm.links.size() && arm.gripper) {
        hand_offset_.push_back(anchor + l.direction * l.length);  // the wrist
      } else if (i + 1 == arm.links.size()) {                     // the hand: a pad at the end of the last link
        Part hand;
        const double s = 2 * arm.hand_radius;
        hand.size = {s, s, s};
        hand.offset.linear() = y_onto(l.direction);
        hand.offset.translation() = anchor + l.direction * (l.length + arm.hand_radius);
        hand.mass = 0.1;
        hand.friction = arm.hand_friction;
        hand.colour = {90, 90, 110};
        parts.push_back(hand);
        hand_offset_.push_back(hand.offset.translation());
      }
      const int body = world_.add_body(parts, G, options);
      // Parts were given in world coordinates of the zero configuration; the body frame is G.
      hinges_.push_back(world_.add_hinge(bodies.empty() ? kStatic : bodies.back(), body, world_anchor, world_axis));
      bodies.push_back(body);
      link_parts_.push_back(std::move(parts));
      link_bodies_.push_back(body);
      anchor += l.direction * l.length;
    }
    Gripper g;
    if (arm.gripper) {
      const GripperSpec& gs = *arm.gripper;
      const Eigen::Vector3d wrist = G * anchor;
      const auto box = [&](const Eigen::Vector3d& size, const Eigen::Vector3d& centre, double friction) {
        Part p;
        p.size = size;
        p.mass = gs.mass;
        p.friction = friction;
        p.colour = {90, 90, 110};
        Eigen::Isometry3d at = Eigen::Isometry3d::Identity();
        at.translation() = centre;
        link_parts_.push_back({p});
        const int b = world_.add_body({p}, at, options);
        link_bodies_.push_back(b);
        return b;
      };
      const Eigen::Vector3d palm_centre = wrist - Eigen::Vector3d(0, 0, gs.palm.z() / 2);
      g.palm = box(gs.palm, palm_centre, 0.3);
      world_.add_ball(bodies.back(), g.palm, wrist);
      g.orientation_motor = world_.add_orientation_motor(g.palm);
      const double x = gs.opening / 2 + gs.finger.x() / 2, z = gs.palm.z() / 2 + gs.finger.z() / 2;
      g.left = box(gs.finger, palm_centre + Eigen::Vector3d(-x, 0, -z), gs.friction);
      g.right = box(gs.finger, palm_centre + Eigen::Vector3d(x, 0, -z), gs.friction);
      g.slide_left = world_.add_slider(g.palm, g.left, Eigen::Vector3d::UnitX());
      g.slide_right = world_.add_slider(g.palm, g.right, Eigen::Vector3d::UnitX());
      world_.set_limits(g.slide_left, 0, gs.opening / 2);
      world_.set_limits(g.slide_right, -gs.opening / 2, 0);
    }
    grippers_.push_back(g);
    palm_targets_.push_back(Eigen::Matrix3d::Identity());
    arm_bodies_.push_back(std::move(bodies));
  }
  hold();
  for (std::size_t a = 0; a < grippers_.size(); ++a)
    if (has_gripper(a)) {
      world_.set_orientation_motor(grippers_[a].orientation_motor, Eigen::Vector3d::Zero(), 20);
      grip(a, false);
    }
}

Eigen::Vector3d Robot::grasp_point(std::size_t arm) const {
  const GripperSpec& gs = *spec_.arms[arm].gripper;
  return world_.pose(grippers_[arm].palm) * Eigen::Vector3d(0, 0, -(gs.palm.z() / 2 + gs.finger.z() * 0.6));
}

double Robot::finger_gap(std::size_t arm) const {
  const Gripper& g = grippers_[arm];
  return spec_.arms[arm].gripper->opening - world_.slider_position(g.slide_left) +
         world_.slider_position(g.slide_right);
}

void Robot::orient_palm(std::size_t arm, double dt) {
  const Eigen::Matrix3d R = world_.pose(grippers_[arm].palm).linear();
  const Eigen::AngleAxisd error(palm_targets_[arm] * R.transpose());
  Eigen::Vector3d w = error.axis() * error.angle() * (0.3 / dt);
  if (w.norm() > 4.0) w *= 4.0 / w.norm();
  world_.set_orientation_motor(grippers_[arm].orientation_motor, w, 20);
}

void Robot::grip(std::size_t arm, bool close) {
  const Gripper& g = grippers_[arm];
  const double force = spec_.arms[arm].gripper->grip_force;
  const double v = close ? 0.15 : -0.15;
  // The left finger closes toward +x, the right toward -x; each squeezes with at most `force`.
  world_.set_motor(g.slide_left, v, close ? force : 40);
  world_.set_motor(g.slide_right, -v, close ? force : 40);
}

std::vector<int> Robot::motors_of(std::size_t arm) const {
  std::vector<int> out;
  int first = 0;
  for (std::size_t a = 0; a < arm; ++a) first += int(spec_.arms[a].joints.size());
  for (std::size_t i = 0; i < spec_.arms[arm].joints.size(); ++i) out.push_back(first + int(i));
  return out;
}

Eigen::VectorXd Robot::joint_angles() const {
  Eigen::VectorXd q(Eigen::Index(hinges_.size()));
  for (std::size_t i = 0; i < hinges_.size(); ++i)
    q(Eigen::Index(i)) = home_(Eigen::Index(i)) + world_.hinge_angle(hinges_[i]);
  return q;
}

Eigen::Vector3d Robot::hand(std::size_t arm) const { return world_.pose(arm_bodies_[arm].back()) * hand_offset_[arm]; }

control::Feedback Robot::hand_feedback(std::size_t arm) const {
  const Eigen::Vector3d p = hand(arm);
  Eigen::MatrixXd J = Eigen::MatrixXd::Zero(3, Eigen::Index(motors()));
  for (const int m : motors_of(arm)) {
    const int h = hinges_[std::size_t(m)];
    J.col(m) = world_.hinge_axis(h).cross(p - world_.hinge_anchor(h));
  }
  return {p, J};
}

control::Feedback Robot::joint_feedback() const {
  return {joint_angles(), Eigen::MatrixXd::Identity(Eigen::Index(motors()), Eigen::Index(motors()))};
}

void Robot::command(const Eigen::VectorXd& du, double dt) {
  const Eigen::VectorXd q = joint_angles();
  const Eigen::VectorXd &lo = lower_, &hi = upper_;
  // Scale the whole vector, not each joint: the hands keep the direction the controllers chose.
  const double fastest = du.cwiseAbs().maxCoeff() / dt;
  const double scale = fastest > spec_.max_joint_speed ? spec_.max_joint_speed / fastest : 1.0;
  for (std::size_t i = 0; i < hinges_.size(); ++i) {
    double v = scale * du(Eigen::Index(i)) / dt;
    // The hard stops: never drive further past a limit.
    if ((q(Eigen::Index(i)) <= lo(Eigen::Index(i)) && v < 0) || (q(Eigen::Index(i)) >= hi(Eigen::Index(i)) && v > 0))
      v = 0;
    world_.set_motor(hinges_[i], v, spec_.max_torque);
  }
  for (std::size_t a = 0; a < grippers_.size(); ++a)
    if (has_gripper(a)) orient_palm(a, dt);
}

void Robot::hold() {
  for (const int h : hinges_) world_.set_motor(h, 0, spec_.max_torque);
  for (const Gripper& g : grippers_)
    if (g.palm >= 0) world_.set_orientation_motor(g.orientation_motor, Eigen::Vector3d::Zero(), 20);
}

std::vector<Drawable> Robot::drawables() const {
  std::vector<Drawable> out;
  for (std::size_t i = 0; i < link_bodies_.size(); ++i)
    out.push_back({&link_parts_[i], world_.pose(link_bodies_[i]), nullptr});
  return out;
}

}  // namespace aspectlab::sim
