// Where an experiment's object model comes from: `--model FILE|NAME|ID` — a model file, a name
// under data/models, or a stored model version (an id, read from the store). With a store, a
// model read from a file is put there too (an unchanged body keeps its version), so every stored
// trial names the model it ran on.
#pragma once
#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "core/model/object_model.hpp"
#include "db/store.hpp"

namespace aspectlab::app {

struct ResolvedModel {
  std::shared_ptr<const ObjectModel> model;
  std::optional<std::int64_t> id;  // its version in the store, when there is one
  std::string source;              // "file:PATH" or "store:ID"
};

bool is_model_id(const std::string& spec);
// A file, a name under data/models (then data/models/baselines), a stored model id, or
// stored:NAME (the newest stored version of that name, as a sweep's learn step writes it).
// Throws std::invalid_argument naming the spec when it is none of these.
ResolvedModel resolve_model(const std::string& spec, const std::string& data_dir, db::Store* store);

}  // namespace aspectlab::app
