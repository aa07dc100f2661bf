// The ODE physics world (double precision): a static table, rigid bodies composed of box and
// cylinder parts, hinges with velocity motors, temporary joints, and the contact forces between
// bodies. Fixed step and seeded (quickStep's generator is reseeded), so a run replays exactly.
// Bodies are addressed by small integers; the world knows nothing of robots or skills.
#pragma once
#include <Eigen/Geometry>
#include <cstdint>
#include <memory>
#include <vector>

#include "sim/scene.hpp"

namespace aspectlab::sim {

constexpr int kStatic = -1;  // the table and the ground, as a body id

struct BodyOptions {
  int group = 0;               // bodies of one nonzero group never collide with each other
  bool collide_static = true;  // false: passes through the table (arm links)
  bool geometry = true;        // false: mass only, touches nothing (a kinematic carrier)
};

class PhysicsWorld {
 public:
  explicit PhysicsWorld(std::uint64_t seed, double step_s = 0.002, Eigen::Vector3d gravity = {0, 0, -9.81});
  ~PhysicsWorld();
  PhysicsWorld(const PhysicsWorld&) = delete;
  PhysicsWorld& operator=(const PhysicsWorld&) = delete;

  void add_table(const TableSpec& table);
  // A rigid body from parts given in its own frame, placed with that frame at `pose`.
  int add_body(const std::vector<Part>& parts, const Eigen::Isometry3d& pose, BodyOptions options = {});
  int add_sphere(double radius, double mass, double friction, const Eigen::Vector3d& position,
                 BodyOptions options = {});

  Eigen::Isometry3d pose(int body) const;                  // the frame the parts were given in
  void set_pose(int body, const Eigen::Isometry3d& pose);  // and stops it
  Eigen::Vector3d linear_velocity(int body) const;
  Eigen::Vector3d angular_velocity(int body) const;
  double speed(int body) const { return linear_velocity(body).norm(); }
  double mass(int body) const;
  Eigen::Vector3d centre_of_mass(int body) const;  // world
  void set_kinematic(int body, bool kinematic);
  // A kinematic body moves at the velocity it is given, pushing dynamic bodies aside.
  void set_velocity(int body, const Eigen::Vector3d& linear, const Eigen::Vector3d& angular);

  // Joints between two bodies (or a body and kStatic). Ids stay valid until removed. A hinge's
  // angle and motor velocity are b's rotation relative to a, right-handed about the axis.
  int add_hinge(int a, int b, const Eigen::Vector3d& anchor, const Eigen::Vector3d& axis);
  int add_ball(int a, int b, const Eigen::Vector3d& anchor);
  int add_fixed(int a, int b);
  int add_slider(int a, int b, const Eigen::Vector3d& axis);  // b slides along axis relative to a
  double slider_position(int joint) const;
  void set_limits(int joint, double lo, double hi);  // hard stops of a hinge or slider
  // A motor on all three world axes of a body's rotation (a motorised gimbal): angular velocity
  // references with a torque limit.
  int add_orientation_motor(int body);
  void set_orientation_motor(int joint, const Eigen::Vector3d& angular_velocity, double max_torque);
  void remove_joint(int joint);
  // Velocity motor on a hinge, slider or angular motor: target speed (rad/s, m/s) with a torque
  // (force) limit.
  void set_motor(int joint, double velocity, double max_torque);
  double hinge_angle(int joint) const;  // relative to the configuration it was attached in
  Eigen::Vector3d hinge_anchor(int joint) const;
  Eigen::Vector3d hinge_axis(int joint) const;

  // Total contact load between two bodies over the last step (newtons); kStatic for the table.
  double contact_force(int a, int b) const;
  // The load between body a and one part of body b.
  double contact_force(int a, int b, std::size_t b_part) const;

  void step(int n = 1);
  double time() const { return time_; }
  double step_s() const { return step_s_; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  double step_s_;
  double time_ = 0;
};

}  // namespace aspectlab::sim
