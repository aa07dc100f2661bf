// The scenarios this lab can run: every object model under DATA/models/*.json, loaded and
// validated at start and stored as a model version (a changed file becomes a new version),
// so each trial names the exact model it used; a scene file of the same name (validated too)
// lets its trials run in the simulated world. Shared by the server and the CLI.
#pragma once
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "core/model/object_model.hpp"
#include "db/store.hpp"
#include "sim/scene.hpp"

namespace aspectlab::app {

struct Scenario {
  std::string name;
  std::filesystem::path file;
  std::shared_ptr<const ObjectModel> model;
  std::int64_t model_id = 0;
  std::shared_ptr<const sim::Scene> scene;  // DATA/scenes/<name>.json when there is one: the sim world
};

class Catalog {
 public:
  // Throws ModelError for an invalid model file: a broken file must be fixed, not skipped.
  static Catalog load(const std::filesystem::path& data_dir, db::Store& store);

  const Scenario* find(const std::string& name) const;
  const std::vector<Scenario>& scenarios() const { return scenarios_; }
  std::vector<std::string> names() const;

 private:
  std::vector<Scenario> scenarios_;
};

// The data directory: $ASPECTLAB_DATA, else the source tree's data/.
std::filesystem::path default_data_dir();
// The git version logged with trials: $ASPECTLAB_GIT_VERSION, else the one built in.
std::string git_version();
std::string host_name();

}  // namespace aspectlab::app
