// The experiment registry: an experiment declared in this file alone (a toy: random actions on
// the two-box model world through the one loop) is listed, validated, run and documented like
// the lab's own; and the lab's five are all there.
#include "app/experiment_registry.hpp"

#include <gtest/gtest.h>

#include "app/experiments.hpp"
#include "core/experiment/recognition_experiment.hpp"
#include "core/model/model_json.hpp"
#include "core/plan/random_planner.hpp"
#include "core/world/model_world.hpp"

namespace aspectlab::app {
namespace {

using nlohmann::json;

ExperimentSpec toy() {
  return {
      .name = "toy-random-walk",
      .description = "random actions on the two-box model world (a test's own experiment)",
      .parameters = {trials_parameter(5, 50),
                     seed_parameter(),
                     integer_parameter("max_actions", 3, "actions per trial", 1, 10),
                     {.name = "note", .type = Parameter::Type::String, .description = "optional"},
                     {.name = "verbose",
                      .type = Parameter::Type::Flag,
                      .default_value = false,
                      .description = "command line only",
                      .rest = false}},
      .run =
          [](const json& p, const ExperimentContext& ctx) {
            const ObjectModel m = load_model(std::string(ASPECTLAB_SOURCE_DIR) + "/data/models/two-boxes.json");
            ModelWorld world(m);
            RandomPlanner planner(m.num_actions());
            auto filter = make_filter("bayes", m);
            EpisodeConfig config;
            config.max_actions = p["max_actions"];
            config.stop = ctx.stop;
            long actions = 0;
            TrialHooks hooks;
            hooks.end = [&](int i, const EpisodeResult& r) {
              actions += r.actions;
              ctx.progress({{"trials_done", i + 1}});
            };
            run_trials(world, planner, *filter, p["trials"], p["seed"], config, hooks);
            return json{{"actions", actions}, {"note", p.value("note", "")}};
          },
  };
}

struct ToyRegistered : ::testing::Test {
  void SetUp() override { ExperimentRegistry::instance().add(toy()); }
  void TearDown() override { ExperimentRegistry::instance().remove("toy-random-walk"); }
};

TEST(ExperimentRegistry, HoldsTheLabsExperimentsInNameOrder) {
  std::vector<std::string> names;
  for (const auto& s : ExperimentRegistry::instance().all()) names.push_back(s.name);
  EXPECT_EQ(names, (std::vector<std::string>{"box-goal", "box-recognition", "grasp-and-place", "learn", "mallet-lift",
                                             "searchtrack", "visual-recognition"}));
  EXPECT_THROW(ExperimentRegistry::instance().add({.name = "box-goal"}), std::logic_error);
}

TEST_F(ToyRegistered, IsListedRunAndDocumentedFromItsDeclarationAlone) {
  const ExperimentSpec* spec = ExperimentRegistry::instance().find("toy-random-walk");
  ASSERT_NE(spec, nullptr);
  const json p = ExperimentRegistry::read_parameters(*spec, {{"trials", 4}}, true);
  EXPECT_EQ(p, (json{{"trials", 4}, {"seed", 1}, {"max_actions", 3}}));  // defaults filled, the optional left out
  int heard = 0;
  ExperimentContext ctx;
  ctx.progress = [&](const json&) { ++heard; };
  const json a = spec->run(p, ctx), b = spec->run(p, ctx);
  EXPECT_EQ(a, b);              // a seed gives one result
  EXPECT_EQ(a["actions"], 12);  // with these seeds every trial spends its 3 actions (none reaches 0.99 sooner)
  EXPECT_EQ(heard, 8);
  // The OpenAPI request schema gains it, with its parameters; the command-line-only one is not there.
  const json schema = ExperimentRegistry::instance().openapi_request_schema();
  const json* toy_schema = nullptr;
  for (const json& s : schema["oneOf"])
    if (s["properties"]["name"]["const"] == "toy-random-walk") toy_schema = &s;
  ASSERT_NE(toy_schema, nullptr);
  EXPECT_EQ((*toy_schema)["properties"]["max_actions"]["maximum"], 10);
  EXPECT_FALSE((*toy_schema)["properties"].contains("verbose"));
  EXPECT_EQ((*toy_schema)["additionalProperties"], false);
}

TEST_F(ToyRegistered, RefusesWhatItsDeclarationDoesNotAllowNamingTheField) {
  const ExperimentSpec& spec = *ExperimentRegistry::instance().find("toy-random-walk");
  const auto refused = [&](const json& given, bool rest, const std::string& field, const std::string& code) {
    try {
      ExperimentRegistry::read_parameters(spec, given, rest);
      ADD_FAILURE() << given.dump() << " was accepted";
    } catch (const ParameterError& e) {
      EXPECT_EQ(e.field, field) << e.what();
      EXPECT_EQ(e.code, code) << e.what();
      EXPECT_NE(std::string(e.what()).find(field), std::string::npos) << e.what();
    }
  };
  refused({{"trials", 0}}, true, "trials", "invalid_value");
  refused({{"trials", 51}}, true, "trials", "invalid_value");
  refused({{"trials", "4"}}, true, "trials", "wrong_type");
  refused({{"trials", 2.5}}, true, "trials", "wrong_type");
  refused({{"note", 3}}, true, "note", "wrong_type");
  refused({{"bogus", 1}}, true, "bogus", "unknown_field");
  refused({{"verbose", true}}, true, "verbose", "unknown_field");  // command line only
  EXPECT_EQ(ExperimentRegistry::read_parameters(spec, {{"verbose", true}}, false)["verbose"], true);
}

TEST(ExperimentRegistry, ChoicesAndRestPatternsAreChecked) {
  const ExperimentSpec& spec = *ExperimentRegistry::instance().find("box-recognition");
  EXPECT_THROW(ExperimentRegistry::read_parameters(spec, {{"planner", "nope"}}, false), ParameterError);
  // A model path is fine on the command line, never over REST.
  EXPECT_NO_THROW(ExperimentRegistry::read_parameters(spec, {{"model", "/tmp/x.json"}}, false));
  EXPECT_THROW(ExperimentRegistry::read_parameters(spec, {{"model", "/etc/passwd"}}, true), ParameterError);
}

}  // namespace
}  // namespace aspectlab::app
