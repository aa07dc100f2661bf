// The uBot skills' effects in physics, each judged by the world (poses, contacts), never by the
// skill's own report alone.
#include "sim/ubot_skills.hpp"

#include <gtest/gtest.h>

#include "core/model/model_json.hpp"
#include "sim/sim_world.hpp"

namespace aspectlab::sim {
namespace {

const std::string kData = std::string(ASPECTLAB_SOURCE_DIR) + "/data";

struct Fixture {
  Scene scene = load_scene(kData + "/scenes/two-boxes.json");
  ObjectModel model = load_model(kData + "/models/two-boxes.json");
  SimWorld world{scene, model};
  std::size_t program(const std::string& name) const { return *model.find_program(name); }
  char run(const std::string& name) {
    world.execute(program(name));
    return control::to_char(world.last_skill().state);
  }
};

Fixture& fixture() {
  static Fixture f;
  return f;
}

TEST(UbotSkills, PullBringsAFarBoxIntoReach) {
  Fixture& f = fixture();
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    f.world.reset(Presentation{.region = "far"}, seed);
    ASSERT_EQ(f.world.region(), "far");
    const double y0 = f.world.object_pose().translation().y();
    EXPECT_EQ(f.run("GRASP"), '-') << "seed " << seed;  // out of reach before
    EXPECT_EQ(f.run("PULL"), '1') << "seed " << seed << ": " << f.world.last_skill().reason;
    EXPECT_LT(f.world.object_pose().translation().y(), y0 - 0.15) << "seed " << seed;
    EXPECT_EQ(f.world.region(), "near") << "seed " << seed;
    EXPECT_EQ(f.run("GRASP"), '1') << "seed " << seed << ": in reach after";
  }
}

TEST(UbotSkills, GraspFailsOutOfReachAndSucceedsInReach) {
  Fixture& f = fixture();
  for (std::uint64_t seed = 20; seed < 30; ++seed) {
    f.world.reset(Presentation{.region = "far"}, seed);
    const Eigen::Vector3d before = f.world.object_pose().translation();
    EXPECT_EQ(f.run("GRASP"), '-') << "seed " << seed;
    EXPECT_LT((f.world.object_pose().translation() - before).norm(), 0.01);  // nothing was touched
    EXPECT_EQ(f.world.last_skill().gamma(), Gamma::Minus);
    f.world.reset(Presentation{.region = "near"}, seed);
    EXPECT_EQ(f.run("GRASP"), '1') << "seed " << seed << ": " << f.world.last_skill().reason;
    EXPECT_EQ(f.world.last_skill().gamma(), Gamma::Plus);
  }
}

// The face of the box (in its own frame) that points along a world direction.
Eigen::Vector3d face_toward(const Eigen::Matrix3d& R, const Eigen::Vector3d& world_dir) {
  Eigen::Vector3d n = R.transpose() * world_dir;
  Eigen::Index i;
  n.cwiseAbs().maxCoeff(&i);
  Eigen::Vector3d face = Eigen::Vector3d::Zero();
  face(i) = n(i) > 0 ? 1 : -1;
  return face;
}

void expect_quarter_turns(const std::string& skill, const Eigen::Vector3d& axis) {
  Fixture& f = fixture();
  int on_expected_face = 0;
  for (int trial = 0; trial < 100; ++trial) {
    f.world.reset(Presentation{.region = "near", .orientation = std::size_t(trial)}, std::uint64_t(1000 + trial));
    const Eigen::Matrix3d expected = Eigen::AngleAxisd(M_PI / 2, axis) * f.world.object_pose().linear();
    f.run(skill);
    const Eigen::Matrix3d R = f.world.object_pose().linear();
    const bool top = face_toward(R, Eigen::Vector3d::UnitZ()) == face_toward(expected, Eigen::Vector3d::UnitZ());
    const bool front = face_toward(R, -Eigen::Vector3d::UnitY()) == face_toward(expected, -Eigen::Vector3d::UnitY());
    if (top && front) ++on_expected_face;
  }
  EXPECT_GE(on_expected_face, 95) << skill;
  ::testing::Test::RecordProperty(skill + "_on_expected_face_of_100", on_expected_face);
}

TEST(UbotSkills, RotateXLeavesTheBoxOnTheExpectedFace) { expect_quarter_turns("ROTATE-X", Eigen::Vector3d::UnitX()); }
TEST(UbotSkills, RotateZLeavesTheBoxOnTheExpectedFace) { expect_quarter_turns("ROTATE-Z", Eigen::Vector3d::UnitZ()); }

// A turn about the box's far edge leaves it one depth (0.2 m) farther away, out of the arms'
// reach (as Figs. 4.7 and 5.2 have it: a PULL between two turns), so it reads '-' there; a second
// turn does not start, and PULL brings the box back.
TEST(UbotSkills, ATurnPushesTheBoxOutOfReachSoTheNextNeedsAPullFirst) {
  Fixture& f = fixture();
  const auto turned_from = [&](const Eigen::Matrix3d& before) {
    return Eigen::AngleAxisd(f.world.object_pose().linear() * before.transpose()).angle() > M_PI / 4;
  };
  for (const std::string turn : {"ROTATE-X", "ROTATE-Z"})
    for (std::uint64_t seed = 1; seed <= 5; ++seed) {
      f.world.reset(Presentation{.region = "near"}, 300 + seed);
      const Eigen::Isometry3d p0 = f.world.object_pose();
      EXPECT_EQ(f.run(turn), '-') << turn << " seed " << seed << ": " << f.world.last_skill().reason;
      EXPECT_TRUE(turned_from(p0.linear())) << turn << " seed " << seed << ": " << f.world.last_skill().reason;
      const Eigen::Isometry3d p1 = f.world.object_pose();
      EXPECT_NEAR(p1.translation().y() - p0.translation().y(), 0.2, 0.03) << turn << " seed " << seed;
      EXPECT_NEAR(p1.translation().x(), p0.translation().x(), 0.03) << turn << " seed " << seed;
      EXPECT_EQ(f.world.region(), "far") << turn << " seed " << seed;
      EXPECT_EQ(f.run(turn), '-') << turn << " seed " << seed;
      EXPECT_LT((f.world.object_pose().translation() - p1.translation()).norm(), 0.01) << "out of reach: nothing moves";
      EXPECT_EQ(f.run("PULL"), '1') << turn << " seed " << seed << ": " << f.world.last_skill().reason;
      EXPECT_EQ(f.world.region(), "near") << turn << " seed " << seed;
      const Eigen::Matrix3d pulled = f.world.object_pose().linear();
      f.run(turn);
      EXPECT_TRUE(turned_from(pulled)) << turn << " seed " << seed << ": " << f.world.last_skill().reason;
    }
}

// From the far presentation: PULL, a turn, PULL again, a turn again: each PULL brings the box
// back into reach from where the turn before left it (Fig. 4.7's PULL ROTATE-Z PULL ROTATE-Z).
TEST(UbotSkills, PullAndTurnAlternateFromAFarBox) {
  Fixture& f = fixture();
  for (std::uint64_t seed = 1; seed <= 12; ++seed) {
    f.world.reset(Presentation{.region = "far"}, 500 + seed);
    const std::string turn = seed % 2 ? "ROTATE-Z" : "ROTATE-X";
    for (int round = 0; round < 2; ++round) {
      const Eigen::Vector3d at = f.world.object_pose().translation();
      ASSERT_EQ(f.run("PULL"), '1') << "seed " << seed << " round " << round << " from (" << at.x() << ", " << at.y()
                                    << "): " << f.world.last_skill().reason;
      ASSERT_EQ(f.world.region(), "near") << "seed " << seed << " round " << round;
      const Eigen::Matrix3d before = f.world.object_pose().linear();
      f.run(turn);
      EXPECT_GT(Eigen::AngleAxisd(f.world.object_pose().linear() * before.transpose()).angle(), M_PI / 4)
          << turn << " seed " << seed << " round " << round << ": " << f.world.last_skill().reason;
      EXPECT_EQ(f.run("GRASP"), '-') << "seed " << seed << " round " << round << ": out of reach after the turn";
    }
  }
}

TEST(UbotSkills, RotationNeedsAGraspSoAFarBoxStaysAsItIs) {
  Fixture& f = fixture();
  f.world.reset(Presentation{.region = "far"}, 7);
  const Eigen::Isometry3d before = f.world.object_pose();
  EXPECT_EQ(f.run("ROTATE-X"), '-');
  EXPECT_TRUE(f.world.object_pose().isApprox(before, 1e-3));
}

TEST(UbotSkills, ARunReplaysExactlyFromItsSeed) {
  Fixture& f = fixture();
  const auto run = [&] {
    f.world.reset({}, 42);
    f.run("PULL");
    f.run("ROTATE-Z");
    return f.world.object_pose().matrix();
  };
  EXPECT_EQ(run(), run());
}

}  // namespace
}  // namespace aspectlab::sim
