// The ODE physics world (double precision): a table top and rigid boxes that settle on it,
// stepped at a fixed rate and seeded so a run replays exactly. The first slice of sim/;
// robots, cameras and skills build on it.
#pragma once
#include <array>
#include <cstdint>
#include <memory>

namespace aspectlab::sim {

struct BoxSpec {
  double size = 0.2;  // edge length, m
  double mass = 0.5;  // kg
  double friction = 0.8;
  std::array<double, 3> position{0, 0, 0.5};
};

struct BoxPose {
  std::array<double, 3> position;
  std::array<double, 4> quaternion;  // w, x, y, z
};

class PhysicsWorld {
 public:
  explicit PhysicsWorld(std::uint64_t seed, double step_s = 0.002);
  ~PhysicsWorld();
  PhysicsWorld(const PhysicsWorld&) = delete;
  PhysicsWorld& operator=(const PhysicsWorld&) = delete;

  int add_box(const BoxSpec& spec);
  void step(int n = 1);
  BoxPose pose(int box) const;
  double speed(int box) const;  // linear speed, m/s

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace aspectlab::sim
