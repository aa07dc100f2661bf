// A robot's arms as articulated ODE bodies: each arm a serial chain of links joined by
// motorised hinges (velocity references with a torque limit), ending in a hand pad. The robot
// publishes the control basis's feedback entities (hand positions with their Jacobians over
// every motor, the joint angles) and takes joint-velocity references from controllers.
#pragma once
#include <Eigen/Geometry>
#include <array>
#include <vector>

#include "core/control/controller.hpp"
#include "sim/physics_world.hpp"
#include "sim/renderer.hpp"
#include "sim/scene.hpp"

namespace aspectlab::sim {

class Robot {
 public:
  Robot(PhysicsWorld& world, const RobotSpec& spec, int collision_group);

  const RobotSpec& spec() const { return spec_; }
  std::size_t arms() const { return spec_.arms.size(); }
  std::size_t motors() const { return hinges_.size(); }
  std::vector<int> motors_of(std::size_t arm) const;  // τ of one arm

  Eigen::VectorXd joint_angles() const;
  const Eigen::VectorXd& lower_limits() const { return lower_; }
  const Eigen::VectorXd& upper_limits() const { return upper_; }
  const Eigen::VectorXd& home() const { return home_; }  // also ODE's zero of every hinge
  Eigen::Vector3d hand(std::size_t arm) const;
  int hand_body(std::size_t arm) const { return arm_bodies_[arm].back(); }
  double reach(std::size_t arm) const { return spec_.arms[arm].reach(); }
  Eigen::Vector3d shoulder(std::size_t arm) const { return spec_.arms[arm].base; }

  // σ = hand position; ∂σ/∂u from each hinge's axis and anchor: a_i × (p_hand - p_i).
  control::Feedback hand_feedback(std::size_t arm) const;
  control::Feedback joint_feedback() const;  // σ = q, ∂σ/∂u = I

  // Δu from the controllers for a control period of dt seconds: velocity references Δu/dt,
  // clamped to the robot's joint speed.
  void command(const Eigen::VectorXd& du, double dt);
  void hold();

  // The gripper of an arm that has one (ArmSpec::gripper).
  bool has_gripper(std::size_t arm) const { return grippers_[arm].palm >= 0; }
  Eigen::Vector3d grasp_point(std::size_t arm) const;  // between the fingertips
  std::array<int, 2> fingers(std::size_t arm) const { return {grippers_[arm].left, grippers_[arm].right}; }
  double finger_gap(std::size_t arm) const;
  // The palm's orientation (world from palm) that command() turns it toward every period.
  void set_palm_target(std::size_t arm, const Eigen::Matrix3d& target) { palm_targets_[arm] = target; }
  void grip(std::size_t arm, bool close);

  std::vector<Drawable> drawables() const;

 private:
  struct Gripper {
    int palm = -1, left = -1, right = -1;
    int orientation_motor = -1, slide_left = -1, slide_right = -1;
  };
  void orient_palm(std::size_t arm, double dt);
  std::vector<Gripper> grippers_;
  std::vector<Eigen::Matrix3d> palm_targets_;
  PhysicsWorld& world_;
  RobotSpec spec_;
  std::vector<int> hinges_;                   // all arms' joints, in order
  Eigen::VectorXd lower_, upper_, home_;      // q = home + ODE angle: each hinge was attached at home
  std::vector<std::vector<int>> arm_bodies_;  // links per arm; the last carries the hand
  std::vector<std::vector<Part>> link_parts_;
  std::vector<int> link_bodies_;
  std::vector<Eigen::Vector3d> hand_offset_;  // the hand's centre in its link's frame
};

}  // namespace aspectlab::sim
