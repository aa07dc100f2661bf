#include "app/model_source.hpp"

#include <filesystem>
#include <stdexcept>

#include "core/model/model_json.hpp"

namespace aspectlab::app {

bool is_model_id(const std::string& spec) {
  return !spec.empty() && spec.size() < 19 && spec.find_first_not_of("0123456789") == std::string::npos;
}

ResolvedModel resolve_model(const std::string& spec, const std::string& data_dir, db::Store* store) {
  ResolvedModel r;
  if (spec.starts_with("stored:")) {  // the newest stored version of a name (a sweep's learned model)
    const std::string name = spec.substr(7);
    if (!store) throw std::invalid_argument("--model " + spec + ": a stored model needs --db");
    const auto row = store->latest_model(name);
    if (!row) throw std::invalid_argument("--model " + spec + ": no model named '" + name + "' in the store");
    r.model = std::make_shared<ObjectModel>(model_from_json(row->body, "model " + spec));
    r.id = row->id;
    r.source = "store:" + std::to_string(row->id);
    return r;
  }
  if (!std::filesystem::exists(spec) && is_model_id(spec)) {
    if (!store) throw std::invalid_argument("--model " + spec + ": a stored model id needs --db");
    const auto row = store->model(std::stoll(spec));
    if (!row) throw std::invalid_argument("--model " + spec + ": no such model in the store");
    r.model = std::make_shared<ObjectModel>(model_from_json(row->body, "model " + spec));
    r.id = row->id;
    r.source = "store:" + spec;
    return r;
  }
  // A file; else a name under models/ (the learned defaults), then under models/baselines/
  // (hand-made and generated models, kept to compare with and as test fixtures).
  std::filesystem::path file = spec;
  for (const char* dir : {"models", "models/baselines"})
    if (!std::filesystem::exists(file)) file = std::filesystem::path(data_dir) / dir / (spec + ".json");
  if (!std::filesystem::exists(file))
    throw std::invalid_argument("--model " + spec + ": not a file, a name under " + data_dir + "/models or " +
                                data_dir + "/models/baselines, or a stored model id");
  r.model = std::make_shared<ObjectModel>(load_model(file));
  r.source = "file:" + file.string();
  if (store) r.id = store->put_model(r.model->name, r.source, model_to_json(*r.model));
  return r;
}

}  // namespace aspectlab::app
