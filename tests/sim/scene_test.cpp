#include "sim/scene.hpp"

#include <gtest/gtest.h>

#include <fstream>

#include <nlohmann/json.hpp>

namespace aspectlab::sim {
namespace {

const std::string kScene = std::string(ASPECTLAB_SOURCE_DIR) + "/data/scenes/two-boxes.json";

std::string error_of(const std::string& text) {
  try {
    parse_scene(text, "test.json");
  } catch (const SceneError& e) { return e.what(); }
  return "";
}

nlohmann::json scene_json() { return nlohmann::json::parse(std::ifstream(kScene)); }

TEST(Scene, TheTwoBoxesSceneLoads) {
  const Scene s = load_scene(kScene);
  EXPECT_EQ(s.name, "two-boxes");
  ASSERT_EQ(s.objects.size(), 2u);
  EXPECT_EQ(s.objects[0].tags.size(), 6u);
  EXPECT_EQ(s.tag_ids(), (std::vector<int>{1, 2, 3, 4, 5}));
  EXPECT_EQ(s.placement.orientations.size(), 24u);
  ASSERT_TRUE(s.robot);
  EXPECT_EQ(s.robot->arms.size(), 2u);
  EXPECT_EQ(s.camera.width, 640);
}

TEST(Scene, ErrorsNameTheFileAndTheField) {
  auto j = scene_json();
  j["objects"][1]["tags"][2]["face"] = "+w";
  EXPECT_EQ(error_of(j.dump()), "test.json: objects[1].tags[2].face: expected one of +x -x +y -y +z -z");
  j = scene_json();
  j["objects"][0]["tags"][0]["size"] = 0.5;
  EXPECT_EQ(error_of(j.dump()), "test.json: objects[0].tags[0].size: the tag is larger than its face");
  j = scene_json();
  j["camera"].erase("fx");
  EXPECT_EQ(error_of(j.dump()), "test.json: camera.fx: missing required field");
  j = scene_json();
  j["robot"]["arms"][0]["joints"][1]["home"] = 5;
  EXPECT_EQ(error_of(j.dump()), "test.json: robot.arms[0].joints[1].home: home is outside the limits");
  j = scene_json();
  j["objects"][0]["parts"][0]["shape"] = "sphere";
  EXPECT_EQ(error_of(j.dump()),
            "test.json: objects[0].parts[0].shape: expected \"box\" or \"cylinder\", got \"sphere\"");
  j = scene_json();
  j["programs"] = nlohmann::json::array({{{"name", "TRACK-red"}, {"kind", "tactile"}, {"skill", "track-hue"}}});
  EXPECT_EQ(error_of(j.dump()), "test.json: programs[0].kind: expected \"visual\" or \"manual\", got 'tactile'");
  j = scene_json();
  j["placement"]["presented_in"] = {"far", "behind"};
  EXPECT_EQ(error_of(j.dump()), "test.json: placement.presented_in[1]: expected the name of a region of \"regions\"");
  EXPECT_NE(error_of("{\"format\": 3").find("test.json: not JSON"), std::string::npos);
}

// Strict: a field the reader does not know is refused where it is (a typo loses nothing quietly).
TEST(Scene, UnknownFieldsAreRefusedWithTheirPath) {
  auto j = scene_json();
  j["camera"]["fov"] = 60;
  EXPECT_EQ(error_of(j.dump()).rfind("test.json: camera.fov: unknown field", 0), 0u) << error_of(j.dump());
  j = scene_json();
  j["objects"][1]["parts"][0]["colur"] = {1, 2, 3};
  EXPECT_EQ(error_of(j.dump()).rfind("test.json: objects[1].parts[0].colur: unknown field", 0), 0u);
  j = scene_json();
  j["robot"]["arms"][1]["links"][0]["lenght"] = 0.3;
  EXPECT_EQ(error_of(j.dump()).rfind("test.json: robot.arms[1].links[0].lenght: unknown field", 0), 0u);
  j = scene_json();
  j["gravity"] = {0, 0, -9.81};  // belongs under physics
  EXPECT_EQ(error_of(j.dump()).rfind("test.json: gravity: unknown field", 0), 0u);
  j = scene_json();
  j["camera"]["fx"] = "525";
  EXPECT_EQ(error_of(j.dump()), "test.json: camera.fx: expected a number, got the string \"525\"");
}

// Each program is bound to a registered skill with that skill's arguments, checked against the scene.
TEST(Scene, ProgramsAreBoundToRegisteredSkills) {
  const Scene s = load_scene(kScene);
  ASSERT_NE(s.program("ROTATE-X"), nullptr);
  EXPECT_EQ(s.program("ROTATE-X")->skill, "rotate-two-handed");
  EXPECT_TRUE(s.program("ROTATE-X")->axis.isApprox(Eigen::Vector3d::UnitX()));
  EXPECT_EQ(s.program("TRACK-tag4")->tag, 4);
  EXPECT_EQ(s.program("LIFT"), nullptr);
  EXPECT_EQ(s.repertoire().size(), s.programs.size());

  const auto with_program = [](nlohmann::json program) {
    auto j = scene_json();
    j["programs"] = nlohmann::json::array({program});
    return error_of(j.dump());
  };
  EXPECT_EQ(with_program({{"name", "X"}, {"kind", "manual"}, {"skill", "juggle"}})
                .rfind("test.json: programs[0].skill: no skill 'juggle'; registered: ", 0),
            0u);
  EXPECT_EQ(with_program({{"name", "X"}, {"kind", "manual"}, {"skill", "track-tag"}, {"tag", 1}}),
            "test.json: programs[0].kind: skill 'track-tag' gives a visual program, but the program is manual");
  EXPECT_EQ(with_program({{"name", "X"}, {"kind", "visual"}, {"skill", "track-tag"}, {"tag", 9}}),
            "test.json: programs[0].tag: no object in the scene carries tag 9");
  EXPECT_EQ(with_program({{"name", "X"}, {"kind", "visual"}, {"skill", "track-tag"}}),
            "test.json: programs[0].tag: missing required field");
  EXPECT_EQ(with_program({{"name", "X"}, {"kind", "visual"}, {"skill", "track-hue"}, {"feature", "teal"}}),
            "test.json: programs[0].feature: no hue 'teal' in the scene's perception.hues");
  EXPECT_EQ(with_program({{"name", "X"}, {"kind", "manual"}, {"skill", "rotate-two-handed"}, {"axis", "w"}}),
            "test.json: programs[0].axis: expected \"x\", \"y\" or \"z\"");
  EXPECT_EQ(with_program({{"name", "X"}, {"kind", "manual"}, {"skill", "place-grasped"}, {"region", "moon"}}),
            "test.json: programs[0].region: no region 'moon' in the scene's placement.regions");
  {
    auto mallet = nlohmann::json::parse(std::ifstream(std::string(ASPECTLAB_SOURCE_DIR) + "/data/scenes/mallet.json"));
    mallet["programs"] = nlohmann::json::array({{{"name", "X"},
                                                 {"kind", "visual"},
                                                 {"skill", "track-blob"},
                                                 {"feature", "red"},
                                                 {"eccentricity", {0.2, 1.5}}}});
    EXPECT_EQ(error_of(mallet.dump()), "test.json: programs[0].eccentricity: eccentricities are 0..1");
  }
  // An argument the skill does not take is refused too.
  EXPECT_EQ(with_program({{"name", "X"}, {"kind", "manual"}, {"skill", "press-and-draw"}, {"axis", "x"}})
                .rfind("test.json: programs[0].axis: unknown field", 0),
            0u);
  auto j = scene_json();
  j["programs"].push_back(j["programs"][0]);
  EXPECT_EQ(error_of(j.dump()), "test.json: programs[10].name: duplicate program name 'TRACK-tag1'");
}

TEST(Scene, ObjectsArePresentedWhereTheSceneSays) {
  // Secs. 4.4 and 5.2: the boxes start out of reach (the plans of Figs. 4.6, 4.7 and 5.2 begin
  // with PULL) or in reach (Fig. 5.3 begins with ROTATE-Z).
  EXPECT_EQ(load_scene(kScene).placement.presented_in, (std::vector<std::string>{"far", "near"}));
  auto j = scene_json();
  j["placement"].erase("presented_in");
  EXPECT_EQ(parse_scene(j.dump(), "test.json").placement.presented_in, (std::vector<std::string>{"far", "near"}));
}

TEST(Scene, FaceFramesAreRightHandedAndOutward) {
  for (const std::string& f : face_names()) {
    const FaceFrame fr = face_frame({0.2, 0.3, 0.4}, f);
    EXPECT_TRUE(fr.u.cross(fr.v).isApprox(fr.normal)) << f;
  }
  EXPECT_DOUBLE_EQ(face_frame({0.2, 0.3, 0.4}, "-z").offset, 0.2);
}

}  // namespace
}  // namespace aspectlab::sim
