#include "sim/sim_world.hpp"

#include <gtest/gtest.h>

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
    ASSERT_EQ(z.readings.size(), 5u);  // the five TRACK-tag programs
    for (const Reading& r : z.readings) {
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
  world.reset({model.find_object("box2"), std::nullopt}, 3, {"far", std::nullopt});
  const std::size_t grasp = *model.find_program("GRASP");
  const Observation z = world.execute(grasp);
  ASSERT_EQ(z.readings.size(), 6u);
  EXPECT_EQ(z.readings.back().program, grasp);
  EXPECT_EQ(z.readings.back().gamma, Gamma::Minus);  // far: out of reach
  EXPECT_EQ(world.true_object(), *model.find_object("box2"));
  EXPECT_EQ(world.true_aspect().rfind("far:", 0), 0u);
}

TEST(SimWorld, ResetShowsARequestedAspect) {
  const Scene scene = load_scene(kData + "/scenes/two-boxes.json");
  const ObjectModel model = load_model(kData + "/models/two-boxes.json");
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

}  // namespace
}  // namespace aspectlab::sim
