// The OpenAPI document in the repo is the source of truth: it must list exactly the routes
// the server serves, and the server must serve exactly that document.
#include <fstream>
#include <set>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "app/experiment_registry.hpp"
#include "core/plan/planner_registry.hpp"
#include "server/api.hpp"
#include "server/problem.hpp"

namespace aspectlab::server {
namespace {

nlohmann::json repo_document() {
  std::ifstream in(std::string(ASPECTLAB_SOURCE_DIR) + "/server/openapi.json");
  return nlohmann::json::parse(in);
}

TEST(OpenApi, DocumentsExactlyTheRoutesTheServerServes) {
  const nlohmann::json doc = repo_document();
  EXPECT_EQ(doc["openapi"], "3.1.0");
  std::set<std::string> documented, served;
  for (auto& [path, ops] : doc["paths"].items())
    for (auto& [method, op] : ops.items()) {
      std::string m = method;
      for (char& c : m) c = char(std::toupper(static_cast<unsigned char>(c)));
      documented.insert(m + " " + path);
      EXPECT_TRUE(op.contains("responses")) << m << " " << path;
    }
  for (const RouteSpec& r : Api::routes()) served.insert(r.method + " " + r.pattern);
  EXPECT_EQ(documented, served);
}

// The experiment request is generated from the experiments' declarations; the file must hold
// what they say (`aspectlab experiment --openapi-schema` prints it).
TEST(OpenApi, TheExperimentRequestIsWhatTheRegistryDeclares) {
  EXPECT_EQ(repo_document()["components"]["schemas"]["ExperimentTaskRequest"],
            app::ExperimentRegistry::instance().openapi_request_schema());
}

TEST(OpenApi, TheBuiltInDocumentIsTheRepositorysFile) {
  EXPECT_EQ(nlohmann::json::parse(Api::openapi_document()), repo_document());
}

TEST(OpenApi, EveryReferenceResolves) {
  const nlohmann::json doc = repo_document();
  std::function<void(const nlohmann::json&)> walk = [&](const nlohmann::json& j) {
    if (j.is_object()) {
      if (auto r = j.find("$ref"); r != j.end()) {
        const std::string ref = *r;
        ASSERT_EQ(ref.rfind("#/", 0), 0u) << ref;
        EXPECT_TRUE(doc.contains(nlohmann::json::json_pointer(ref.substr(1)))) << "unresolved " << ref;
      }
      for (auto& [k, v] : j.items()) walk(v);
    } else if (j.is_array()) {
      for (const auto& v : j) walk(v);
    }
  };
  walk(doc);
}

TEST(OpenApi, DocumentsEveryProblemCodeTheServerUses) {
  const nlohmann::json doc = repo_document();
  std::set<std::string> documented, used;
  for (const auto& c : doc["components"]["schemas"]["Problem"]["properties"]["code"]["enum"]) documented.insert(c);
  for (const auto& [code, meaning] : problem_codes()) used.insert(code);
  EXPECT_EQ(documented, used);
}

TEST(OpenApi, ListsThePlannersTheServerKnows) {
  std::set<std::string> documented, known;
  const nlohmann::json doc = repo_document();
  for (const auto& p : doc["components"]["schemas"]["RecognizeRequest"]["properties"]["planner"]["enum"])
    documented.insert(p);
  for (const auto& p : planner_names()) known.insert(p.name);
  EXPECT_EQ(documented, known);
}

}  // namespace
}  // namespace aspectlab::server
