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
      if (i + 1 == arm.links.size()) {  // the hand: a pad at the end of the last link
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
      hinge_offset_.push_back(j.home);
      bodies.push_back(body);
      link_parts_.push_back(std::move(parts));
      link_bodies_.push_back(body);
      anchor += l.direction * l.length;
    }
    arm_bodies_.push_back(std::move(bodies));
  }
  hold();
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
    q(Eigen::Index(i)) = hinge_offset_[i] + world_.hinge_angle(hinges_[i]);
  return q;
}

Eigen::VectorXd Robot::lower_limits() const {
  std::vector<double> v;
  for (const auto& a : spec_.arms)
    for (const auto& j : a.joints) v.push_back(j.limits[0]);
  return Eigen::Map<Eigen::VectorXd>(v.data(), Eigen::Index(v.size()));
}

Eigen::VectorXd Robot::upper_limits() const {
  std::vector<double> v;
  for (const auto& a : spec_.arms)
    for (const auto& j : a.joints) v.push_back(j.limits[1]);
  return Eigen::Map<Eigen::VectorXd>(v.data(), Eigen::Index(v.size()));
}

Eigen::VectorXd Robot::home() const {
  std::vector<double> v;
  for (const auto& a : spec_.arms)
    for (const auto& j : a.joints) v.push_back(j.home);
  return Eigen::Map<Eigen::VectorXd>(v.data(), Eigen::Index(v.size()));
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
  const Eigen::VectorXd lo = lower_limits(), hi = upper_limits();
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
}

void Robot::hold() {
  for (const int h : hinges_) world_.set_motor(h, 0, spec_.max_torque);
}

std::vector<Drawable> Robot::drawables() const {
  std::vector<Drawable> out;
  for (std::size_t i = 0; i < link_bodies_.size(); ++i)
    out.push_back({&link_parts_[i], world_.pose(link_bodies_[i]), nullptr});
  return out;
}

}  // namespace aspectlab::sim
