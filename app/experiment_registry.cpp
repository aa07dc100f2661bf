#include "app/experiment_registry.hpp"

#include <algorithm>
#include <cmath>
#include <regex>
#include <set>

#include "core/util/json_reader.hpp"

namespace aspectlab::app {

using nlohmann::json;

Parameter integer_parameter(std::string name, std::int64_t default_value, std::string description, std::int64_t min,
                            std::int64_t max) {
  return {.name = std::move(name),
          .type = Parameter::Type::Integer,
          .default_value = default_value,
          .description = std::move(description),
          .min = double(min),
          .max = double(max)};
}

Parameter number_parameter(std::string name, double default_value, std::string description, double min, double max) {
  return {.name = std::move(name),
          .type = Parameter::Type::Number,
          .default_value = default_value,
          .description = std::move(description),
          .min = min,
          .max = max};
}

Shard parse_shard(const std::string& text) {
  const auto slash = text.find('/');
  const auto number = [&](const std::string& s) {
    if (s.empty() || s.size() > 6 || s.find_first_not_of("0123456789") != std::string::npos)
      throw std::invalid_argument("shard '" + text + "' is not I/N (e.g. 0/4)");
    return std::stoi(s);
  };
  if (slash == std::string::npos) throw std::invalid_argument("shard '" + text + "' is not I/N (e.g. 0/4)");
  const Shard s{number(text.substr(0, slash)), number(text.substr(slash + 1))};
  if (s.count < 1 || s.index >= s.count)
    throw std::invalid_argument("shard '" + text + "': I must be in [0, N) and N at least 1");
  return s;
}

std::string Parameter::cli_name() const {
  std::string s = "--" + name;
  std::replace(s.begin(), s.end(), '_', '-');
  return s;
}

ExperimentRegistry& ExperimentRegistry::instance() {
  static ExperimentRegistry registry;
  return registry;
}

void ExperimentRegistry::add(ExperimentSpec spec) {
  if (find(spec.name)) throw std::logic_error("experiment '" + spec.name + "' is registered twice");
  const auto at = std::lower_bound(specs_.begin(), specs_.end(), spec.name,
                                   [](const ExperimentSpec& s, const std::string& n) { return s.name < n; });
  specs_.insert(at, std::move(spec));
}

bool ExperimentRegistry::remove(const std::string& name) {
  return std::erase_if(specs_, [&](const ExperimentSpec& s) { return s.name == name; }) > 0;
}

const ExperimentSpec* ExperimentRegistry::find(const std::string& name) const {
  for (const ExperimentSpec& s : specs_)
    if (s.name == name) return &s;
  return nullptr;
}

namespace {

std::string range_text(const Parameter& p) {
  const auto num = [](double x) {
    json j = std::floor(x) == x && std::abs(x) < 1e15 ? json(std::int64_t(x)) : json(x);
    return j.dump();
  };
  if (p.min && p.max) return "in [" + num(*p.min) + ", " + num(*p.max) + "]";
  if (p.min) return ">= " + num(*p.min);
  return "<= " + num(*p.max);
}

// One declared parameter read with the lab's strict reader: its type, then its range, choices or pattern.
json read_one(const Parameter& p, const JsonReader& r, bool over_rest) {
  const json& v = r.raw(p.name);
  const auto invalid = [&](const std::string& why) { r.invalid(why + ", got " + v.dump(), p.name); };
  switch (p.type) {
    case Parameter::Type::Integer: {
      // Declared bounds are doubles: past ±2^63 they mean "no bound".
      const auto bound = [](std::optional<double> x, std::int64_t none) {
        return !x || std::abs(*x) >= 9.2e18 ? none : std::int64_t(*x);
      };
      return r.integer(p.name, bound(p.min, INT64_MIN), bound(p.max, INT64_MAX));
    }
    case Parameter::Type::Number: {
      const double x = r.number(p.name);
      if ((p.min && x < *p.min) || (p.max && x > *p.max)) invalid("must be " + range_text(p));
      return v;
    }
    case Parameter::Type::Flag:
      return r.boolean(p.name);
    case Parameter::Type::String: {
      const std::string s = r.string(p.name);
      if (!p.choices.empty() && std::find(p.choices.begin(), p.choices.end(), s) == p.choices.end()) {
        std::string known;
        for (const auto& c : p.choices) known += (known.empty() ? "" : ", ") + c;
        invalid("must be one of " + known);
      }
      if (over_rest && p.rest_pattern && !std::regex_match(s, std::regex(*p.rest_pattern)))
        invalid("must match " + *p.rest_pattern);
      return v;
    }
  }
  return v;
}

}  // namespace

json ExperimentRegistry::read_parameters(const ExperimentSpec& spec, const json& given, bool over_rest) {
  if (!given.is_object())
    throw ParameterError("", "wrong_type", std::string("parameters must be a JSON object, got ") + given.type_name());
  try {
    const JsonReader r(given, "parameters of experiment " + spec.name);
    json out = json::object();
    for (const Parameter& p : spec.parameters) {
      if (over_rest && !p.rest) continue;
      if (r.has(p.name))
        out[p.name] = read_one(p, r, over_rest);
      else if (!p.default_value.is_null())
        out[p.name] = p.default_value;
    }
    r.done();
    return out;
  } catch (const JsonReadError& e) {
    throw ParameterError::about_field(
        e.path(), e.code(),
        e.code() == "unknown_field" ? "is not a parameter of experiment '" + spec.name + "'" : e.message());
  }
}

json ExperimentRegistry::openapi_request_schema() const {
  json one_of = json::array();
  for (const ExperimentSpec& s : specs_) {
    if (!s.over_rest) continue;
    json properties = {{"kind", {{"const", "experiment"}}}, {"name", {{"const", s.name}}}};
    for (const Parameter& p : s.parameters) {
      if (!p.rest) continue;
      json schema;
      switch (p.type) {
        case Parameter::Type::Integer:
          schema["type"] = "integer";
          break;
        case Parameter::Type::Number:
          schema["type"] = "number";
          break;
        case Parameter::Type::Flag:
          schema["type"] = "boolean";
          break;
        case Parameter::Type::String:
          schema["type"] = "string";
          if (!p.choices.empty()) schema["enum"] = p.choices;
          if (p.rest_pattern) schema["pattern"] = *p.rest_pattern;
          break;
      }
      if (p.min) schema["minimum"] = p.type == Parameter::Type::Integer ? json(std::int64_t(*p.min)) : json(*p.min);
      if (p.max) schema["maximum"] = p.type == Parameter::Type::Integer ? json(std::int64_t(*p.max)) : json(*p.max);
      if (!p.default_value.is_null()) schema["default"] = p.default_value;
      schema["description"] = p.description;
      properties[p.name] = schema;
    }
    one_of.push_back({{"type", "object"},
                      {"title", s.name},
                      {"description", s.description},
                      {"required", {"kind", "name"}},
                      {"additionalProperties", false},
                      {"properties", properties}});
  }
  return {{"oneOf", one_of}};
}

}  // namespace aspectlab::app
