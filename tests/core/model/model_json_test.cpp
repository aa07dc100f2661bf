#include "core/model/model_json.hpp"

#include <filesystem>
#include <functional>

#include <gtest/gtest.h>

#include "../../support/tiny_model.hpp"

namespace aspectlab {
namespace {

using nlohmann::json;

TEST(ModelJson, TheTwoBoxesModelLoadsWithItsPrograms) {
  const ObjectModel m = load_model(testing::source_path("data/models/two-boxes.json"));
  EXPECT_EQ(m.name, "two-boxes");
  EXPECT_EQ(m.num_objects(), 2u);
  for (const char* p : {"PULL", "GRASP", "ROTATE-X", "ROTATE-Z", "TRACK-tag1", "TRACK-tag5"})
    EXPECT_TRUE(m.find_program(p)) << p;
  // Every transition row is a distribution.
  for (const ObjectClass& o : m.objects)
    for (const auto& rows : o.transition)
      for (const TransitionRow& row : rows) {
        double s = 0;
        for (const Successor& x : row) s += x.p;
        EXPECT_NEAR(s, 1.0, 1e-6);
      }
}

TEST(ModelJson, RoundTripsThroughJsonAndThroughAFile) {
  const ObjectModel m = load_model(testing::source_path("data/models/two-boxes.json"));
  const json once = model_to_json(m);
  const ObjectModel back = model_from_json(once, "memory");
  EXPECT_EQ(model_to_json(back), once);

  const auto file = std::filesystem::temp_directory_path() / "aspectlab-roundtrip-model.json";
  save_model(back, file);
  EXPECT_EQ(model_to_json(load_model(file)), once);
  std::filesystem::remove(file);

  EXPECT_EQ(model_to_json(model_from_json(model_to_json(testing::tiny_model()), "x")),
            model_to_json(testing::tiny_model()));
}

TEST(ModelJson, APriorForEachPresentationRoundTripsAndIsTheBeliefsStart) {
  json j = testing::tiny_model_json();
  for (json& o : j["objects"]) o["prior_when_presented"] = {{"far", {{"x0", 1.0}}}, {"near", {{"x1", 1.0}}}};
  const ObjectModel m = model_from_json(j, "memory");
  EXPECT_EQ(model_to_json(model_from_json(model_to_json(m), "again")), model_to_json(m));
  const ObjectModel far = presented_in(m, "far");
  EXPECT_EQ(far.presented, "far");
  EXPECT_EQ(far.objects[1].prior, (std::vector<double>{1.0, 0.0}));
  EXPECT_EQ(presented_in(m, "near").objects[0].prior, (std::vector<double>{0.0, 1.0}));
  try {
    presented_in(m, "side");
    FAIL() << "a region the model has no prior for";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("region 'side'"), std::string::npos) << e.what();
  }
}

TEST(ModelJson, AnActionWithoutTransitionsLeavesTheAspectUnchanged) {
  const ObjectModel m = testing::tiny_model();
  const TransitionRow& row = m.successors(0, 0, 1);  // A, SEE, x1
  ASSERT_EQ(row.size(), 1u);
  EXPECT_EQ(row[0].aspect, 1u);
  EXPECT_EQ(row[0].p, 1.0);
}

struct BadModel {
  std::string name;
  std::function<void(json&)> mutate;
  std::string field;    // the field the error must name
  std::string message;  // and a part of what it says
};

class ModelValidation : public ::testing::TestWithParam<BadModel> {};

TEST_P(ModelValidation, NamesTheFileTheFieldAndWhatWasExpected) {
  json j = testing::tiny_model_json();
  GetParam().mutate(j);
  try {
    model_from_json(j, "models/bad.json");
    FAIL() << "accepted an invalid model";
  } catch (const ModelError& e) {
    EXPECT_EQ(e.source(), "models/bad.json");
    EXPECT_EQ(e.field(), GetParam().field);
    EXPECT_NE(std::string(e.what()).find(GetParam().message), std::string::npos) << e.what();
    EXPECT_EQ(std::string(e.what()).rfind("models/bad.json: " + GetParam().field + ": ", 0), 0u) << e.what();
  }
}

INSTANTIATE_TEST_SUITE_P(
    EveryError, ModelValidation,
    ::testing::Values(
        BadModel{"root_not_object", [](json& j) { j = json::array(); }, "(root)", "expected an object"},
        BadModel{"wrong_format", [](json& j) { j["format"] = "v0"; }, "format", "expected \"aspectlab.model/1\""},
        BadModel{"missing_name", [](json& j) { j.erase("name"); }, "name", "missing required field"},
        BadModel{"unknown_top_field", [](json& j) { j["colour"] = 1; }, "colour", "unknown field"},
        BadModel{"programs_not_array", [](json& j) { j["programs"] = 3; }, "programs", "expected an array, got number"},
        BadModel{"no_programs", [](json& j) { j["programs"] = json::array(); }, "programs", "at least one program"},
        BadModel{"bad_kind", [](json& j) { j["programs"][1]["kind"] = "haptic"; }, "programs[1].kind",
                 "expected \"visual\" or \"manual\""},
        BadModel{"duplicate_program", [](json& j) { j["programs"][1]["name"] = "SEE"; }, "programs[1].name",
                 "duplicate program 'SEE'"},
        BadModel{"program_name_type", [](json& j) { j["programs"][0]["name"] = 5; }, "programs[0].name",
                 "expected a string, got number"},
        BadModel{"missing_p_plus", [](json& j) { j["aspects"][0]["p_plus"].erase("PUSH"); }, "aspects[0].p_plus",
                 "missing program 'PUSH'"},
        BadModel{"unknown_program_in_aspect", [](json& j) { j["aspects"][0]["p_plus"]["FLY"] = 0.5; },
                 "aspects[0].p_plus.FLY", "unknown program 'FLY'"},
        BadModel{"probability_out_of_range", [](json& j) { j["aspects"][1]["p_plus"]["SEE"] = 1.5; },
                 "aspects[1].p_plus.SEE", "expected a probability in [0, 1], got 1.5"},
        BadModel{"probability_type", [](json& j) { j["aspects"][1]["p_plus"]["SEE"] = "high"; },
                 "aspects[1].p_plus.SEE", "expected a probability (number), got string"},
        BadModel{"duplicate_aspect", [](json& j) { j["aspects"][1]["name"] = "x0"; }, "aspects[1].name",
                 "duplicate aspect 'x0'"},
        BadModel{"prior_sum", [](json& j) { j["objects"][1]["prior"]["x1"] = 0.3; }, "objects[1].prior",
                 "probabilities sum to 0.8, expected 1"},
        BadModel{"prior_unknown_aspect",
                 [](json& j) {
                   j["objects"][0]["prior"] = {{"x9", 1.0}};
                 },
                 "objects[0].prior.x9", "unknown aspect 'x9'"},
        BadModel{"missing_prior", [](json& j) { j["objects"][0].erase("prior"); }, "objects[0].prior",
                 "missing required field"},
        BadModel{"presented_prior_sum",
                 [](json& j) {
                   j["objects"][0]["prior_when_presented"]["far"] = {{"x0", 0.5}};
                 },
                 "objects[0].prior_when_presented.far", "probabilities sum to 0.5, expected 1"},
        BadModel{"transition_unknown_action", [](json& j) { j["objects"][0]["transitions"]["JUMP"] = json::object(); },
                 "objects[0].transitions.JUMP", "unknown action 'JUMP'"},
        BadModel{"transition_row_sum", [](json& j) { j["objects"][0]["transitions"]["PUSH"]["x0"]["x1"] = 0.5; },
                 "objects[0].transitions.PUSH.x0", "probabilities sum to 0.9"},
        BadModel{"transition_unknown_target",
                 [](json& j) {
                   j["objects"][1]["transitions"]["PUSH"]["x1"] = {{"x7", 1.0}};
                 },
                 "objects[1].transitions.PUSH.x1.x7", "unknown aspect 'x7'"},
        BadModel{"negative_transition",
                 [](json& j) {
                   j["objects"][0]["transitions"]["PUSH"]["x0"] = {{"x0", -0.5}, {"x1", 1.5}};
                 },
                 "objects[0].transitions.PUSH.x0.x0", "expected a probability in [0, 1], got -0.5"},
        BadModel{"duplicate_object", [](json& j) { j["objects"][1]["name"] = "A"; }, "objects[1].name",
                 "duplicate object 'A'"},
        BadModel{"unknown_object_field", [](json& j) { j["objects"][0]["mass"] = 2; }, "objects[0].mass",
                 "unknown field"},
        BadModel{"no_objects", [](json& j) { j["objects"] = json::array(); }, "objects", "at least one object"}),
    [](const auto& info) { return info.param.name; });

TEST(ModelJson, ASyntaxErrorReportsLineAndColumn) {
  try {
    parse_model("{\n  \"format\": \"aspectlab.model/1\",\n  \"name\": oops\n}", "models/broken.json");
    FAIL();
  } catch (const ModelError& e) {
    EXPECT_EQ(e.source(), "models/broken.json:3:11");
    EXPECT_NE(std::string(e.what()).find("syntax error"), std::string::npos) << e.what();
  }
}

TEST(ModelJson, AMissingFileSaysSo) {
  EXPECT_THROW(
      {
        try {
          load_model("/nonexistent/model.json");
        } catch (const ModelError& e) {
          EXPECT_NE(std::string(e.what()).find("/nonexistent/model.json: (file): cannot open"), std::string::npos);
          throw;
        }
      },
      ModelError);
}

}  // namespace
}  // namespace aspectlab
