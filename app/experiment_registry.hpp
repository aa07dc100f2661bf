// The experiment registry (docs/architecture.md, "Experiments"): each experiment declares its
// name, its parameters and how it runs, once. The CLI's options (`aspectlab experiment NAME
// --trials 200`), the REST request's validation ({"kind": "experiment", "name": NAME,
// "trials": 200}) and the OpenAPI schema of that request all come from the declaration, so
// adding an experiment is one file (a static ExperimentRegistration) plus its test.
#pragma once
#include <cstdio>
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/util/termination.hpp"
#include "db/store.hpp"

namespace aspectlab::app {

struct Parameter {
  enum class Type { Integer, Number, String, Flag };
  std::string name;  // snake_case in JSON; --kebab-case on the command line
  Type type = Type::String;
  nlohmann::json default_value;  // null: optional, absent unless given
  std::string description;
  std::optional<double> min, max;           // Integer, Number
  std::vector<std::string> choices;         // String: one of these
  std::optional<std::string> rest_pattern;  // String over REST (e.g. a model name, never a server path)
  bool rest = true;                         // false: the command line only
  std::string cli_name() const;
};

// Shard `index` of `count` of a batch experiment: the trials k with k mod count = index
// (docs/architecture.md, "Sweeps"). Trial k's seed is the whole batch's, so the shards together
// are the unsharded batch.
struct Shard {
  int index = 0, count = 1;
  bool takes(int trial) const { return trial % count == index; }
  int trials_of(int total) const { return total > index ? (total - index + count - 1) / count : 0; }
  std::string text() const { return std::to_string(index) + "/" + std::to_string(count); }
};
// "I/N" with 0 <= I < N; throws std::invalid_argument saying what is wrong.
Shard parse_shard(const std::string& text);

// What an experiment runs with: where it stores (or nullptr), where data lives, when to stop,
// and who hears its progress (CLI progress lines, a task's progress on the WebSocket). A shard's
// run has its shard and the experiment it joined (the command claims it, db::Store::claim_shard).
struct ExperimentContext {
  db::Store* store = nullptr;
  std::string data_dir;
  Termination stop;
  std::function<void(const nlohmann::json&)> progress = [](const nlohmann::json&) {};
  std::optional<Shard> shard;
  std::optional<std::int64_t> experiment_id;
};

struct ExperimentSpec {
  std::string name;
  std::string description;
  std::vector<Parameter> parameters;
  // `params` has every declared parameter (defaults filled in), checked; returns the findings.
  std::function<nlohmann::json(const nlohmann::json& params, const ExperimentContext&)> run;
  // The findings as a person reads them (the CLI without --json); unset: the JSON, indented.
  std::function<std::string(const nlohmann::json& result)> print;
  // How the CLI prints a progress event on stderr; unset: its JSON; an empty line: nothing (an
  // event for pictures, e.g. a curve's point, whose words another event already gave).
  std::function<std::string(const nlohmann::json& progress)> progress_line;
  bool over_rest = true;  // offered as a server task
  // Set for a batch whose trials are independent: it runs in shards (--shard I/N), and this
  // merges the shards' findings, in shard order, into the whole batch's.
  std::function<nlohmann::json(const std::vector<nlohmann::json>& shards)> merge;
};

// A request that does not fit the declaration: the field, a stable code (unknown_field,
// wrong_type, invalid_value) and what was wrong.
class ParameterError : public std::invalid_argument {
 public:
  ParameterError(std::string field, std::string code, const std::string& message)
      : std::invalid_argument(message), field(std::move(field)), code(std::move(code)) {}
  // "field 'F' DETAIL"; `detail` alone lets a surface name the field its own way (--f DETAIL).
  static ParameterError about_field(const std::string& field, std::string code, const std::string& detail) {
    ParameterError e(field, std::move(code), "field '" + field + "' " + detail);
    e.detail = detail;
    return e;
  }
  std::string field, code;
  std::string detail;  // empty unless made by about_field
};

class ExperimentRegistry {
 public:
  static ExperimentRegistry& instance();
  void add(ExperimentSpec spec);  // throws std::logic_error for a name taken
  bool remove(const std::string& name);
  const ExperimentSpec* find(const std::string& name) const;
  const std::vector<ExperimentSpec>& all() const { return specs_; }  // in name order

  // The given parameters checked against the declaration and completed with defaults.
  // `over_rest`: parameters that are command-line only are refused, rest patterns applied.
  static nlohmann::json read_parameters(const ExperimentSpec& spec, const nlohmann::json& given, bool over_rest);
  // The OpenAPI (JSON Schema) of a REST experiment request: oneOf, one per experiment offered.
  nlohmann::json openapi_request_schema() const;

 private:
  std::vector<ExperimentSpec> specs_;
};

// Declarations most parameters fit: an integer or a number in [min, max] with a default.
Parameter integer_parameter(std::string name, std::int64_t default_value, std::string description, std::int64_t min,
                            std::int64_t max);
Parameter number_parameter(std::string name, double default_value, std::string description, double min, double max);

// Registers at static initialisation: `static const ExperimentRegistration r{{...}};`.
struct ExperimentRegistration {
  explicit ExperimentRegistration(ExperimentSpec spec) { ExperimentRegistry::instance().add(std::move(spec)); }
};

}  // namespace aspectlab::app
