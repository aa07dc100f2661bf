// Object models as JSON files (data/models/*.json, format "aspectlab.model/1"): load with
// validation that names the file, the field and what was expected; save in the same form.
//
//   { "format": "aspectlab.model/1", "name": "...", "description": "...",
//     "programs": [ {"name": "TRACK-tag1", "kind": "visual"|"manual"}, ... ],
//     "aspects":  [ {"name": "...", "p_plus": {program: p(γ=+|x), ...every program}}, ... ],
//     "objects":  [ {"name": "...", "prior": {aspect: P(x|o), ...},
//                    "transitions": {action: {from aspect: {to aspect: P(x'|x,a,o)}}}} ] }
//
// An action without an entry, or an aspect without a row, leaves the aspect unchanged.
#pragma once
#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

#include "core/model/object_model.hpp"

namespace aspectlab {

inline constexpr std::string_view kModelFormat = "aspectlab.model/1";

// Thrown for a model that cannot be used; what() reads "SOURCE: FIELD: message".
class ModelError : public std::runtime_error {
 public:
  ModelError(std::string source, std::string field, const std::string& message);
  const std::string& source() const { return source_; }
  const std::string& field() const { return field_; }

 private:
  std::string source_;
  std::string field_;
};

ObjectModel model_from_json(const nlohmann::json& j, std::string_view source);
nlohmann::json model_to_json(const ObjectModel& m);

// Parses text; a syntax error reports SOURCE:LINE:COL.
ObjectModel parse_model(std::string_view text, std::string_view source);
ObjectModel load_model(const std::filesystem::path& file);
void save_model(const ObjectModel& m, const std::filesystem::path& file);

}  // namespace aspectlab
