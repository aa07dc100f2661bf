// The Dexter skills in physics (Sec. 3.2): the mallet lifts from a handle grasp and slips from a
// head grasp, for the physical reason the dissertation gives (too little friction on the wood);
// the handle-out-of-reach presentation needs GRASP-wood, PULL, then GRASP-red.
#include "sim/dexter_skills.hpp"

#include <gtest/gtest.h>

#include <map>
#include <set>

#include "core/model/model_json.hpp"
#include "sim/sim_world.hpp"
#include "sim/skill_memory.hpp"

namespace aspectlab::sim {
namespace {

const std::string kData = std::string(ASPECTLAB_SOURCE_DIR) + "/data";

struct Mallet {
  Scene scene = load_scene(kData + "/scenes/mallet.json");
  ObjectModel model = load_model(kData + "/models/mallet.json");
  SimWorld world{scene, model};
  char run(const std::string& skill) {
    world.execute(*model.find_program(skill));
    return control::to_char(world.last_skill().state);
  }
  void present(const std::string& region, std::size_t orientation, std::uint64_t seed) {
    world.reset(Presentation{.region = region, .orientation = orientation}, seed);
  }
};

// What the scene's robot can run and be shown, names only (as app::scene_repertoire, which sim
// tests cannot reach).
ObjectModel repertoire_of(const Scene& s) {
  ObjectModel m;
  m.programs = s.repertoire();
  for (const auto& o : s.objects) m.objects.push_back({o.name, {}, {}});
  return m;
}

Mallet& mallet() {
  static Mallet m;
  return m;
}

TEST(DexterSkills, LiftAfterAHandleGraspRaisesTheMallet) {
  Mallet& m = mallet();
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    m.present("in-reach", 0, seed);
    ASSERT_EQ(m.run("GRASP-red"), '1') << "seed " << seed << ": " << m.world.last_skill().reason;
    EXPECT_EQ(m.run("LIFT"), '1') << "seed " << seed << ": " << m.world.last_skill().reason;
  }
}

TEST(DexterSkills, LiftAfterAHeadGraspSlips) {
  Mallet& m = mallet();
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    m.present("in-reach", 0, seed);
    ASSERT_EQ(m.run("GRASP-wood"), '1') << "seed " << seed << ": the head can be grasped";
    // The load leaves the fingers: LIFT loses its reference, '-' (gamma -), unlike a lift that rose.
    EXPECT_EQ(m.run("LIFT"), '-') << "seed " << seed << ": " << m.world.last_skill().reason;
    EXPECT_NE(m.world.last_skill().reason.find("slipped"), std::string::npos) << m.world.last_skill().reason;
  }
}

// PLACE (Sec. 3.3.2) carries what a grasp holds to the scene's goal region: from a handle grasp
// the mallet arrives and rests there; from a head grasp it slips on the way, as on LIFT.
TEST(DexterSkills, PlaceCarriesAHandleGraspToTheGoalAndAHeadGraspSlips) {
  Scene scene = load_scene(kData + "/scenes/mallet.json");
  const ObjectModel model = repertoire_of(scene);
  SimWorld world(scene, model);
  const auto run = [&](const char* program) {
    world.execute(*model.find_program(program));
    return control::to_char(world.last_skill().state);
  };
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    world.reset(Presentation{.region = "in-reach", .orientation = 0}, seed);
    EXPECT_EQ(run("PLACE"), '-') << "nothing held";
    ASSERT_EQ(run("GRASP-red"), '1') << world.last_skill().reason;
    EXPECT_EQ(run("PLACE"), '1') << "seed " << seed << ": " << world.last_skill().reason;
    EXPECT_EQ(world.region(), "goal");  // the object's centre is inside the region
    world.reset(Presentation{.region = "in-reach", .orientation = 0}, seed);
    ASSERT_EQ(run("GRASP-wood"), '1');
    EXPECT_EQ(run("PLACE"), '-') << "seed " << seed << ": " << world.last_skill().reason;
  }
}

TEST(DexterSkills, AHandleOutOfReachIsReachedByPullingTheHead) {
  Mallet& m = mallet();
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    m.present("handle-out-of-reach", 1, seed);
    EXPECT_EQ(m.run("GRASP-red"), '-') << "seed " << seed;
    EXPECT_EQ(m.run("LIFT"), '-') << "nothing is held";
    const double y0 = m.world.object_pose().translation().y();
    EXPECT_EQ(m.run("GRASP-wood"), '1') << "seed " << seed;
    EXPECT_EQ(m.run("PULL"), '1') << "seed " << seed << ": " << m.world.last_skill().reason;
    EXPECT_LT(m.world.object_pose().translation().y(), y0 - 0.09);
    EXPECT_EQ(m.run("GRASP-red"), '1') << "seed " << seed << ": in reach after the pull";
    EXPECT_EQ(m.run("LIFT"), '1') << "seed " << seed << ": " << m.world.last_skill().reason;
  }
}

TEST(DexterSkills, TrackCentresTheHuesBlobWithThePanTiltHead) {
  Mallet& m = mallet();
  m.present("in-reach", 0, 3);
  for (const std::string hue : {"red", "wood"}) {
    EXPECT_EQ(m.run("TRACK-" + hue), '1') << m.world.last_skill().reason;
    const HueBlob* b = m.world.last_percept().largest_blob(hue);
    ASSERT_NE(b, nullptr);
    EXPECT_NEAR(b->centroid.x, m.scene.camera.cx, 25) << hue;
    EXPECT_NEAR(b->centroid.y, m.scene.camera.cy, 25) << hue;
    EXPECT_EQ(m.world.true_state(*m.model.find_program("TRACK-" + hue)), Gamma::Plus);
  }
}

// What tells the crimper from the toy when both show only red: the crimper's two handles, held
// together, carry the load as one red feature; the toy's red peg stands against its blocks, and
// the fingers close on it only where the toy's turn leaves them room.
TEST(DexterSkills, TheCrimperIsHeldByItsHandlesTheToysPegMostlyNot) {
  const Scene s = load_scene(kData + "/scenes/four-objects.json");
  const ObjectModel m = repertoire_of(s);
  SimWorld world(s, m);
  const std::size_t grasp = *m.find_program("GRASP-red");
  int crimper = 0, toy = 0;
  for (std::uint64_t seed = 1; seed <= 12; ++seed) {
    world.reset(Presentation{.object = m.find_object("crimper"), .region = "in-reach"}, seed);
    world.execute(grasp);
    crimper += world.last_skill().state == control::ControllerState::Converged;
    world.reset(Presentation{.object = m.find_object("toy"), .region = "in-reach"}, seed);
    world.execute(grasp);
    toy += world.last_skill().state == control::ControllerState::Converged;
  }
  EXPECT_GE(crimper, 11);  // measured 12 of 12
  EXPECT_LE(toy, 3);       // measured 1 of 12
}

// REACHGRASP as one skill: a visual schema finds and centres the red handle, a force schema
// closes on it around where the head looks. Its schemas learn across trials in one world.
// The mallet scene with REACHGRASP-red bound to the reach-grasp skill, and a model that runs it.
struct ReachGraspMallet {
  Scene scene = [] {
    Scene s = load_scene(kData + "/scenes/mallet.json");
    ProgramSpec reach_grasp;
    reach_grasp.program = {"REACHGRASP-red", ProgramKind::Manual};
    reach_grasp.skill = "reach-grasp";
    reach_grasp.feature = "red";
    s.programs.push_back(reach_grasp);
    return s;
  }();
  ObjectModel model = [] {
    ObjectModel rg;
    rg.programs = {
        {"TRACK-red", ProgramKind::Visual}, {"REACHGRASP-red", ProgramKind::Manual}, {"LIFT", ProgramKind::Manual}};
    rg.objects = {{"mallet", {}, {}}};
    return rg;
  }();
};

TEST(DexterSkills, ReachGraspIsOneSkillWhoseSchemasLearnToHoldTheHandle) {
  ReachGraspMallet m;
  const ObjectModel& rg = m.model;
  SimWorld world(m.scene, rg);
  int held = 0, lifted = 0;
  const int trials = 16;
  for (int i = 0; i < trials; ++i) {
    world.reset(Presentation{.region = "in-reach", .orientation = 0}, std::uint64_t(i + 1));
    const Observation z = world.execute(1);
    ASSERT_EQ(z.readings.back().program, 1u);
    const bool ok = world.last_skill().state == control::ControllerState::Converged;
    if (i >= trials / 2) {
      held += ok;
      if (ok) {
        world.execute(2);
        lifted += world.last_skill().state == control::ControllerState::Converged;
      }
    }
  }
  EXPECT_GE(held, 7);  // of the last 8; measured 8
  // M learns where the fingers hold, not where a lift carries: far out on the handle the grip
  // holds and the mallet's head turns it out of the fingers when lifted.
  EXPECT_GE(lifted, held / 2);  // measured 6 of 8
  // Out of reach the force schema finds no reference it can reach: the program is absorbed.
  world.reset(Presentation{.region = "handle-out-of-reach", .orientation = 1}, 99);
  world.execute(1);
  EXPECT_EQ(world.last_skill().state, control::ControllerState::NoReference) << world.last_skill().reason;
}

TEST(DexterSkills, TheFourObjectsShowTheirHueFeatures) {
  const Scene s = load_scene(kData + "/scenes/four-objects.json");
  TagFamily family;
  Renderer renderer(s, family);
  Perception perception(s, family);
  const std::map<std::string, std::set<std::string>> expected{
      {"crimper", {"red"}}, {"mallet", {"red", "wood"}}, {"hammer", {"wood"}}, {"toy", {"red", "yellow", "blue"}}};
  for (const ObjectSpec& o : s.objects) {
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    const Eigen::AlignedBox3d b = world_bounds(o.parts, T);
    T.translation() = Eigen::Vector3d(0, 0.36, 0) - Eigen::Vector3d(b.center().x(), b.center().y(), b.min().z());
    std::set<std::string> seen;
    for (const auto& blob : perception.perceive(renderer.render({{&o.parts, T, nullptr}})).blobs) seen.insert(blob.hue);
    EXPECT_EQ(seen, expected.at(o.name)) << o.name;
  }
}

// Blobs of a kind (Sec. 3.3.1) tell apart what hue alone does not: the crimper's two handles make
// a large red blob, the toy's peg a small one; the mallet's handle and the hammer's shaft are long.
TEST(DexterSkills, BlobShapesTellTheFourObjectsApartByLooking) {
  const Scene s = load_scene(kData + "/scenes/four-objects.json");
  const ObjectModel m = repertoire_of(s);
  SimWorld world(s, m);
  // + for TRACK-red-large, TRACK-red-long, TRACK-wood-long, in that order.
  const std::map<std::string, std::string> expected{
      {"crimper", "+--"}, {"mallet", "++-"}, {"hammer", "--+"}, {"toy", "---"}};
  for (const auto& [object, signature] : expected)
    for (std::uint64_t seed = 1; seed <= 4; ++seed) {
      world.reset(Presentation{.object = m.find_object(object)}, seed);
      const Observation z = world.observe();
      std::string read;
      for (const char* program : {"TRACK-red-large", "TRACK-red-long", "TRACK-wood-long"})
        for (const Reading& r : z.readings)
          if (r.program == *m.find_program(program)) read += r.gamma == Gamma::Plus ? '+' : '-';
      EXPECT_EQ(read, signature) << object << ", seed " << seed << " (" << world.region() << ")";
    }
}

// What REACHGRASP learns lives in a SkillMemory its owner holds: worlds that share it learn
// together, and a memory saved and restored carries on exactly where the original would.
TEST(DexterSkills, WhatReachGraspLearnedIsKeptOutsideTheWorldAndRestores) {
  ReachGraspMallet m;
  auto memory = std::make_shared<SkillMemory>("mallet-skills");
  SimOptions shared;
  shared.skills = memory;
  SimWorld first(m.scene, m.model, shared);
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    first.reset(Presentation{.region = "in-reach", .orientation = 0}, seed);
    first.execute(1);
  }
  ASSERT_EQ(memory->size(), 1u);
  const int learned = memory->reach_grasp("red", m.scene.camera).force.distribution().presentations();
  EXPECT_GT(learned, 0);

  SimWorld second(m.scene, m.model, shared);  // the same memory: what the first learned is there
  EXPECT_EQ(&second.skills(), memory.get());

  // Saved now and restored into a third world, the next trial goes as it does in the first.
  const nlohmann::json saved = memory->to_json();
  EXPECT_EQ(saved["name"], "mallet-skills");
  SimOptions restored;
  restored.skills = std::make_shared<SkillMemory>(SkillMemory::from_json(saved, m.scene.camera));
  EXPECT_EQ(restored.skills->to_json(), saved);
  SimWorld third(m.scene, m.model, restored);
  for (SimWorld* w : {&first, &third}) {
    w->reset(Presentation{.region = "in-reach", .orientation = 0}, 4);
    w->execute(1);
  }
  EXPECT_EQ(first.last_skill().trajectory, third.last_skill().trajectory);
  EXPECT_EQ(memory->to_json(), restored.skills->to_json());

  // A memory that does not fit is refused, naming where.
  nlohmann::json bad = saved;
  bad["reach_grasp"]["red"]["force"]["q"]["q"] = {1, 2, 3};
  try {
    SkillMemory::from_json(bad, m.scene.camera);
    FAIL() << "accepted a Q table of 3 values";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()).rfind("reach_grasp.red.force: ", 0), 0u) << e.what();
  }
}

}  // namespace
}  // namespace aspectlab::sim
