#include "sim/physics_world.hpp"

#include <gtest/gtest.h>

namespace aspectlab::sim {
namespace {

TEST(PhysicsWorld, ADroppedBoxSettlesOnTheTable) {
  PhysicsWorld w(1);
  BoxSpec b;
  b.size = 0.2;
  b.position = {0.1, 0.3, 0.5};
  const int id = w.add_box(b);
  w.step(1500);  // 3 s
  const BoxPose p = w.pose(id);
  EXPECT_NEAR(p.position[2], 0.1, 0.005);  // half its size above the table
  EXPECT_NEAR(p.position[0], 0.1, 0.01);
  EXPECT_LT(w.speed(id), 1e-3);
}

TEST(PhysicsWorld, TheSameSeedGivesTheSameRun) {
  auto run = [](std::uint64_t seed) {
    PhysicsWorld w(seed);
    BoxSpec b;
    b.position = {0, 0, 0.4};
    const int a = w.add_box(b);
    b.position = {0.05, 0.02, 0.8};
    w.add_box(b);
    w.step(800);
    return w.pose(a).position;
  };
  EXPECT_EQ(run(4), run(4));
}

}  // namespace
}  // namespace aspectlab::sim
