#include "sim/physics_world.hpp"

#include <gtest/gtest.h>

#include <thread>
#include <vector>

namespace aspectlab::sim {
namespace {

Part cube(double size, double mass) {
  Part p;
  p.size = {size, size, size};
  p.mass = mass;
  p.friction = 0.8;
  return p;
}

Eigen::Isometry3d at(double x, double y, double z) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = Eigen::Vector3d(x, y, z);
  return T;
}

TEST(PhysicsWorld, ADroppedBoxSettlesOnTheTable) {
  PhysicsWorld w(1);
  w.add_table({});
  const int id = w.add_body({cube(0.2, 0.5)}, at(0.1, 0.3, 0.5));
  w.step(1500);  // 3 s
  const Eigen::Isometry3d p = w.pose(id);
  EXPECT_NEAR(p.translation().z(), 0.1, 0.005);  // half its size above the table
  EXPECT_NEAR(p.translation().x(), 0.1, 0.01);
  EXPECT_LT(w.speed(id), 1e-3);
}

TEST(PhysicsWorld, TheSameSeedGivesTheSameRun) {
  auto run = [](std::uint64_t seed) {
    PhysicsWorld w(seed);
    w.add_table({});
    const int a = w.add_body({cube(0.2, 0.5)}, at(0, 0.3, 0.4));
    w.add_body({cube(0.2, 0.5)}, at(0.05, 0.32, 0.8));
    w.step(800);
    return w.pose(a).matrix();
  };
  EXPECT_EQ(run(4), run(4));
}

// A server steps worlds on two workers at once: each gives what it gives alone, and nothing
// aborts (ODE's shared threading and its one random generator did, or mixed the runs).
TEST(PhysicsWorld, WorldsSteppedOnSeveralThreadsAtOnceEachGiveWhatTheyGiveAlone) {
  auto run = [](std::uint64_t seed) {
    PhysicsWorld w(seed);
    w.add_table({});
    std::vector<int> ids;
    for (int k = 0; k < 4; ++k) ids.push_back(w.add_body({cube(0.1, 0.3)}, at(0.02 * k, 0.3, 0.3 + 0.15 * k)));
    w.step(1500);
    std::vector<Eigen::Matrix4d> poses;
    for (const int id : ids) poses.push_back(w.pose(id).matrix());
    return poses;
  };
  const auto alone_a = run(5), alone_b = run(6);
  for (int round = 0; round < 3; ++round) {
    std::vector<Eigen::Matrix4d> a, b;
    std::thread ta([&] { a = run(5); }), tb([&] { b = run(6); });
    ta.join();
    tb.join();
    EXPECT_EQ(a, alone_a) << "round " << round;
    EXPECT_EQ(b, alone_b) << "round " << round;
  }
}

TEST(PhysicsWorld, ACompositeBodyKeepsItsFrameAwayFromItsCentreOfMass) {
  PhysicsWorld w(1);
  w.add_table({});
  Part head = cube(0.1, 1.0), handle = cube(0.04, 0.1);
  handle.size = {0.3, 0.04, 0.04};
  handle.offset.translation() = Eigen::Vector3d(0.2, 0, -0.03);
  const int id = w.add_body({head, handle}, at(0, 0.5, 0.05));
  EXPECT_TRUE(w.pose(id).translation().isApprox(Eigen::Vector3d(0, 0.5, 0.05)));
  EXPECT_NEAR(w.mass(id), 1.1, 1e-9);
  w.step(1000);
  EXPECT_LT(w.speed(id), 1e-2);
}

TEST(PhysicsWorld, HingeMotorTurnsTheChildRightHandedAndReportsContactLoad) {
  PhysicsWorld w(1, 0.002, {0, 0, 0});
  const int arm = w.add_body({cube(0.05, 0.2)}, at(0.2, 0, 0.5));
  const int hinge = w.add_hinge(kStatic, arm, {0, 0, 0.5}, {0, 0, 1});
  w.set_motor(hinge, 1.0, 10);
  w.step(250);  // 0.5 s at 1 rad/s
  EXPECT_NEAR(w.hinge_angle(hinge), 0.5, 0.02);
  EXPECT_GT(w.pose(arm).translation().y(), 0.09);  // +z rotation takes +x toward +y
  // A box resting on the table loads it with its weight.
  PhysicsWorld g(2);
  g.add_table({});
  const int box = g.add_body({cube(0.2, 0.5)}, at(0, 0.3, 0.1));
  g.step(200);
  EXPECT_NEAR(g.contact_force(box, kStatic), 0.5 * 9.81, 0.5);
}

}  // namespace
}  // namespace aspectlab::sim
