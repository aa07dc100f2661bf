#include "core/control/controller.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "core/control/controller_state.hpp"
#include "core/control/pseudo_inverse.hpp"

namespace aspectlab::control {
namespace {

// A planar three-link arm in the x-y plane: forward kinematics and its Jacobian, analytically.
constexpr double kLink[3] = {0.4, 0.3, 0.2};

Eigen::Vector3d hand(const Eigen::Vector3d& q) {
  double a = 0, x = 0, y = 0;
  for (int i = 0; i < 3; ++i) {
    a += q(i);
    x += kLink[i] * std::cos(a);
    y += kLink[i] * std::sin(a);
  }
  return {x, y, 0};
}

Feedback hand_feedback(const Eigen::Vector3d& q) {
  Eigen::MatrixXd J = Eigen::MatrixXd::Zero(3, 3);
  for (int j = 0; j < 3; ++j) {
    double a = 0;
    for (int i = 0; i < 3; ++i) {
      a += q(i);
      if (i >= j) {
        J(0, j) -= kLink[i] * std::sin(a);
        J(1, j) += kLink[i] * std::cos(a);
      }
    }
  }
  return {hand(q), J};
}

Feedback joint_feedback(const Eigen::Vector3d& q) { return {q, Eigen::MatrixXd::Identity(3, 3)}; }

TEST(Controller, QuadraticPositionPotentialConvergesToItsReference) {
  const Eigen::Vector3d target(0.3, 0.5, 0);
  const Controller reach(cartesian_position(target), "hand", {0, 1, 2}, 0.2);
  Eigen::Vector3d q(0.1, 0.3, 0.2);
  double phi0 = 0, phi = 0;
  for (int k = 0; k < 200; ++k) {
    const auto t = reach.evaluate(hand_feedback(q));
    ASSERT_TRUE(t);
    if (k == 0) phi0 = t->phi;
    phi = t->phi;
    q += t->du;
  }
  EXPECT_GT(phi0, 1e-2);
  EXPECT_LT(phi, 1e-12);
  EXPECT_LT((hand(q) - target).norm(), 1e-6);
}

TEST(Controller, SubordinateNeverChangesThePrimaryOutput) {
  const Controller reach(cartesian_position({0.3, 0.5, 0}), "hand", {0, 1, 2}, 0.2);
  Eigen::VectorXd lo(3), hi(3);
  lo << -0.5, -0.5, -0.5;
  hi << 2.5, 2.5, 2.5;
  const Controller limits(joint_limits(lo, hi), "q", {0, 1, 2}, 0.2);
  const Controller posture(configuration(Eigen::Vector3d(1.0, -1.0, 0.5)), "q", {0, 1, 2}, 0.2);
  Eigen::Vector3d q(0.1, 0.3, 0.2);
  for (int k = 0; k < 100; ++k) {
    const auto t1 = reach.evaluate(hand_feedback(q));
    const auto t2 = limits.evaluate(joint_feedback(q));
    const auto t3 = posture.evaluate(joint_feedback(q));
    const Eigen::VectorXd primary_only = subject_to({*t1});
    const Eigen::VectorXd both = subject_to({*t1, *t2});
    const Eigen::VectorXd three = subject_to({*t1, *t2, *t3});
    // J1 Δu is the same with or without the subordinates: the projected part is in J1's null space.
    EXPECT_LT((t1->J * (both - primary_only)).norm(), 1e-9);
    EXPECT_LT((t1->J * (three - primary_only)).norm(), 1e-9);
    q += three;
  }
  // The task still converges with both subordinates running.
  EXPECT_LT((hand(q) - Eigen::Vector3d(0.3, 0.5, 0)).norm(), 1e-6);
}

TEST(Controller, JointLimitPotentialInTheNullSpaceMovesTheRedundantJointTowardMidRange) {
  const Controller reach(cartesian_position({0.3, 0.5, 0}), "hand", {0, 1, 2}, 0.2);
  Eigen::VectorXd lo(3), hi(3);
  lo << -3, -3, -0.2;
  hi << 3, 3, 0.2;  // the last joint prefers 0
  const Controller limits(joint_limits(lo, hi), "q", {0, 1, 2}, 0.1);
  Eigen::Vector3d q(0.2, 0.6, 0.9);
  Eigen::Vector3d q_alone = q;
  for (int k = 0; k < 400; ++k) {
    q += subject_to({*reach.evaluate(hand_feedback(q)), *limits.evaluate(joint_feedback(q))});
    q_alone += reach.evaluate(hand_feedback(q_alone))->du;
  }
  EXPECT_LT((hand(q) - Eigen::Vector3d(0.3, 0.5, 0)).norm(), 1e-6);
  EXPECT_LT(std::abs(q(2)), std::abs(q_alone(2)) - 0.2);
}

TEST(Controller, MotorsOutsideTauDoNotMove) {
  const Controller reach(cartesian_position({0.3, 0.5, 0}), "hand", {1, 2}, 0.2);
  const auto t = reach.evaluate(hand_feedback(Eigen::Vector3d(0.1, 0.3, 0.2)));
  EXPECT_EQ(t->du(0), 0.0);
  EXPECT_NE(t->du(1), 0.0);
}

TEST(Controller, MissingFeedbackIsNoReference) {
  const Controller reach(cartesian_position({0.3, 0.5, 0}), "hand", {0, 1, 2}, 0.2);
  EXPECT_FALSE(reach.evaluate(std::nullopt));
}

TEST(PseudoInverse, IsExactAwayFromSingularitiesAndBoundedAtThem) {
  Eigen::MatrixXd J(2, 3);
  J << 1, 0, 2, 0, 1, 1;
  const Eigen::MatrixXd P = damped_pseudo_inverse(J);
  EXPECT_LT((J * P - Eigen::MatrixXd::Identity(2, 2)).norm(), 1e-9);
  EXPECT_LT((P - J.completeOrthogonalDecomposition().pseudoInverse()).norm(), 1e-9);
  Eigen::MatrixXd S(2, 2);
  S << 1, 1, 1, 1 + 1e-9;  // nearly singular: the exact inverse has entries ~1e9
  EXPECT_LT(damped_pseudo_inverse(S).norm(), 1e3);
  // A fully extended arm: the controller's step stays small.
  const Controller reach(cartesian_position({0.95, 0.0, 0}), "hand", {0, 1, 2}, 0.2);
  const auto t = reach.evaluate(hand_feedback(Eigen::Vector3d(0, 0, 0)));
  EXPECT_LT(t->du.norm(), 1.0);
}

TEST(ControllerState, ClassifiesRecordedPhiTraces) {
  const double dt = 0.01;
  std::vector<std::optional<double>> decay;
  for (int k = 0; k < 100; ++k) decay.push_back(std::exp(-0.1 * k));
  // Early in an exponential descent the potential still moves: transient.
  EXPECT_EQ(classify({decay.begin(), decay.begin() + 5}, dt, 0.5), ControllerState::Transient);
  // At its end |φ̇| < ε: converged.
  EXPECT_EQ(classify(decay, dt, 0.5), ControllerState::Converged);
  // A trace that loses its reference stays '-' even if φ comes back (absorbing).
  auto lost = decay;
  lost[50] = std::nullopt;
  EXPECT_EQ(classify(lost, dt, 0.5), ControllerState::NoReference);
  // Nothing evaluated yet: unknown.
  EXPECT_EQ(classify({}, dt, 0.5), ControllerState::Unknown);
  EXPECT_EQ(gamma_of(ControllerState::Converged), Gamma::Plus);
  EXPECT_EQ(gamma_of(ControllerState::Transient), Gamma::Plus);
  EXPECT_EQ(gamma_of(ControllerState::NoReference), Gamma::Minus);
  EXPECT_EQ(gamma_of(ControllerState::Unknown), Gamma::Minus);
}

TEST(ControllerState, OneNoisySampleDoesNotFlipAConvergedController) {
  StateClassifier c(0.5, 4);
  double t = 0;
  for (int k = 0; k < 20; ++k, t += 0.01) c.update(0.1, t);
  EXPECT_EQ(c.state(), ControllerState::Converged);
  c.update(0.1 + 0.001, t);  // 0.1/s over one sample, averaged over the window
  EXPECT_EQ(c.state(), ControllerState::Converged);
}

}  // namespace
}  // namespace aspectlab::control
