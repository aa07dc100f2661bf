#include "app/catalog.hpp"

#include <unistd.h>
#include <algorithm>
#include <cstdlib>

#include "app/worlds.hpp"
#include "core/model/model_json.hpp"
#include "git_version.hpp"  // generated at every build: ASPECTLAB_BUILT_GIT_VERSION

#ifndef ASPECTLAB_SOURCE_DIR
#define ASPECTLAB_SOURCE_DIR "."
#endif

namespace aspectlab::app {

Catalog Catalog::load(const std::filesystem::path& data_dir, db::Store& store) {
  Catalog c;
  const auto dir = data_dir / "models";
  if (!std::filesystem::is_directory(dir)) throw std::runtime_error(dir.string() + ": no such directory (--data?)");
  std::vector<std::filesystem::path> files;
  for (const auto& e : std::filesystem::directory_iterator(dir))
    if (e.is_regular_file() && e.path().extension() == ".json") files.push_back(e.path());
  std::sort(files.begin(), files.end());
  for (const auto& f : files) {
    auto model = std::make_shared<ObjectModel>(load_model(f));
    const std::int64_t id = store.put_model(model->name, "file:" + f.filename().string(), model_to_json(*model));
    std::shared_ptr<const sim::Scene> scene;
    if (std::filesystem::exists(scene_file(data_dir.string(), model->name)))
      scene = shared_scene(data_dir.string(), model->name);
    c.scenarios_.push_back({model->name, f, std::move(model), id, std::move(scene)});
  }
  return c;
}

const Scenario* Catalog::find(const std::string& name) const {
  for (const Scenario& s : scenarios_)
    if (s.name == name) return &s;
  return nullptr;
}

std::vector<std::string> Catalog::names() const {
  std::vector<std::string> out;
  for (const Scenario& s : scenarios_) out.push_back(s.name);
  return out;
}

std::filesystem::path default_data_dir() {
  if (const char* d = std::getenv("ASPECTLAB_DATA"); d && *d) return d;
  return std::filesystem::path(ASPECTLAB_SOURCE_DIR) / "data";
}

std::string git_version() {
  if (const char* v = std::getenv("ASPECTLAB_GIT_VERSION"); v && *v) return v;
  return ASPECTLAB_BUILT_GIT_VERSION;
}

std::string host_name() {
  char h[256] = {};
  gethostname(h, sizeof h - 1);
  return h;
}

}  // namespace aspectlab::app
