#include "sim/sim_world.hpp"

#include <gtest/gtest.h>

#include "core/belief/particle_filter.hpp"
#include "core/model/model_json.hpp"

namespace aspectlab::sim {
namespace {

const std::string kData = std::string(ASPECTLAB_SOURCE_DIR) + "/data";

TEST(SimWorld, VisualProgramsReadWhatPerceptionFinds) {
  const Scene scene = load_scene(kData + "/scenes/two-boxes.json");
  const ObjectModel model = load_model(kData + "/models/two-boxes.json");
  SimWorld world(scene, model);
  int agree = 0, readings = 0;
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    world.reset({}, seed);
    const Observation z = world.observe();
    ASSERT_EQ(z.readings.size(), 6u);  // the five TRACK-tag programs and REACHABLE
    for (const Reading& r : z.readings) {
      if (model.programs[r.program].name == "REACHABLE") {  // the squeeze's reference: in reach
        EXPECT_EQ(r.gamma == Gamma::Plus, world.region() == "near") << "seed " << seed;
        continue;
      }
      const int tag = std::stoi(model.programs[r.program].name.substr(9));
      EXPECT_EQ(r.gamma == Gamma::Plus, world.last_percept().sees_tag(tag));
      agree += world.true_state(r.program) == r.gamma;
      ++readings;
    }
    EXPECT_EQ(world.true_state(*model.find_program("PULL")), std::nullopt);
  }
  EXPECT_EQ(agree, readings);  // the perception test's exactness, seen through the World seam
}

TEST(SimWorld, ExecuteAddsTheSkillsOwnState) {
  const Scene scene = load_scene(kData + "/scenes/two-boxes.json");
  const ObjectModel model = load_model(kData + "/models/two-boxes.json");
  SimWorld world(scene, model);
  world.reset(Presentation{.object = model.find_object("box2"), .region = "far"}, 3);
  const std::size_t grasp = *model.find_program("GRASP");
  const Observation z = world.execute(grasp);
  ASSERT_EQ(z.readings.size(), 7u);  // the six read at every observation, and GRASP
  EXPECT_EQ(z.readings.back().program, grasp);
  EXPECT_EQ(z.readings.back().gamma, Gamma::Minus);  // far: out of reach
  EXPECT_EQ(world.true_object(), *model.find_object("box2"));
  EXPECT_EQ(world.true_aspect().rfind("far:", 0), 0u);
}

TEST(SimWorld, ResetShowsARequestedAspect) {
  // The geometry baseline names its aspects as the sim does (region:tags).
  const Scene scene = load_scene(kData + "/scenes/two-boxes.json");
  const ObjectModel model = load_model(kData + "/models/baselines/two-boxes-geometry.json");
  SimWorld world(scene, model);
  const std::size_t aspect = model.find_aspect("near:tag1+tag4").value();
  world.reset({model.find_object("box1"), aspect}, 9);
  EXPECT_EQ(world.true_aspect(), "near:tag1+tag4");
}

TEST(SimWorld, RefusesProgramsItCannotRun) {
  const Scene scene = load_scene(kData + "/scenes/two-boxes.json");
  ObjectModel model = load_model(kData + "/models/two-boxes.json");
  model.programs.push_back({"FLY", ProgramKind::Manual});
  try {
    SimWorld world(scene, model);
    FAIL() << "accepted FLY";
  } catch (const SceneError& e) {
    EXPECT_NE(std::string(e.what()).find("cannot run program 'FLY'"), std::string::npos);
  }
}

// The box's position measured from its fiducials, and followed by the particle filter: where
// PULL draws the box in (34 cm here, further than the motion model's diffusion), the estimate
// goes with it.
TEST(SimWorld, MeasuresWhereTheBoxIsAndTheParticleFilterFollowsIt) {
  const Scene scene = load_scene(kData + "/scenes/two-boxes.json");
  const ObjectModel model = load_model(kData + "/models/two-boxes.json");
  SimWorld world(scene, model);
  double worst = 0;
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    world.reset({}, seed);
    const Observation z = world.observe();
    ASSERT_TRUE(z.object_xy) << seed;  // a tag is always in view of the fixed camera
    const Eigen::Vector3d truth = world.object_pose().translation();
    worst = std::max(worst, std::hypot((*z.object_xy)[0] - truth.x(), (*z.object_xy)[1] - truth.y()));
  }
  EXPECT_LT(worst, 0.03);  // PnP on 640x480 at ~0.6 m

  ParticleFilter filter(model);
  filter.seed(3);
  filter.reset();
  world.reset(Presentation{.object = model.find_object("box1"), .region = "far"}, 4);
  filter.correct(world.observe());
  const double before = world.object_pose().translation().y();
  const std::size_t pull = *model.find_program("PULL");
  filter.predict(pull);
  filter.correct(world.execute(pull));
  const Eigen::Vector3d after = world.object_pose().translation();
  ASSERT_LT(after.y(), before - 0.05) << "the pull drew the box in";
  const PoseEstimate e = *filter.pose();
  EXPECT_NEAR(e.mean[0], after.x(), 0.03);
  EXPECT_NEAR(e.mean[1], after.y(), 0.03);
}

}  // namespace
}  // namespace aspectlab::sim
