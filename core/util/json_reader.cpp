#include "core/util/json_reader.hpp"

#include <algorithm>
#include <cmath>

namespace aspectlab {
namespace {

using nlohmann::json;

std::string dotted(const std::vector<std::string>& tokens) {
  std::string out;
  for (const std::string& t : tokens) out += t.front() == '[' || out.empty() ? t : "." + t;
  return out;
}

std::string rfc6901(const std::vector<std::string>& tokens) {
  std::string out;
  for (const std::string& t : tokens) {
    out += '/';
    if (t.front() == '[') {
      out += t.substr(1, t.size() - 2);
      continue;
    }
    for (char c : t) out += c == '~' ? "~0" : c == '/' ? "~1" : std::string(1, c);
  }
  return out;
}

std::string with_path(const std::string& source, const std::string& path, const std::string& message) {
  return source + ": " + (path.empty() ? "" : path + ": ") + message;
}

}  // namespace

JsonReadError::JsonReadError(std::string source, std::string path, std::string pointer, std::string code,
                             std::string message)
    : std::runtime_error(with_path(source, path, message)),
      source_(std::move(source)),
      path_(std::move(path)),
      pointer_(std::move(pointer)),
      code_(std::move(code)),
      message_(std::move(message)) {}

JsonReader::JsonReader(const json& j, std::string source)
    : JsonReader(j, std::make_shared<const std::string>(std::move(source)), {}) {}

JsonReader::JsonReader(const json& j, std::shared_ptr<const std::string> source, std::vector<std::string> tokens)
    : j_(j), source_(std::move(source)), tokens_(std::move(tokens)) {
  if (!j_.is_object()) fail("wrong_type", type_error("an object", j_));
}

void JsonReader::fail(const std::string& code, const std::string& message, const std::string& field) const {
  const std::vector<std::string> t = field.empty() ? tokens_ : tokens_of(field);
  throw JsonReadError(*source_, dotted(t), rfc6901(t), code, message);
}

std::vector<std::string> JsonReader::tokens_of(const std::string& field) const {
  std::vector<std::string> t = tokens_;
  t.push_back(field);
  return t;
}

std::string JsonReader::path(const std::string& field) const {
  return dotted(field.empty() ? tokens_ : tokens_of(field));
}
std::string JsonReader::pointer(const std::string& field) const {
  return rfc6901(field.empty() ? tokens_ : tokens_of(field));
}

std::string JsonReader::type_error(const std::string& expected, const json& got) const {
  return "expected " + expected + ", got " +
         (got.is_string() ? "the string " + got.dump() : std::string(got.type_name()));
}

bool JsonReader::has(const std::string& field) const {
  known_.insert(field);
  const auto it = j_.find(field);
  return it != j_.end() && !it->is_null();
}

const json& JsonReader::raw(const std::string& field) const {
  if (!has(field)) fail("missing_field", "missing required field", field);
  return j_.at(field);
}

JsonReader JsonReader::child(const std::string& field) const { return {raw(field), source_, tokens_of(field)}; }

std::size_t JsonReader::count(const std::string& field) const {
  const json& v = raw(field);
  if (!v.is_array()) fail("wrong_type", type_error("an array", v), field);
  return v.size();
}

JsonReader JsonReader::element(const std::string& field, std::size_t i) const {
  const json& v = raw(field);
  if (!v.is_array() || i >= v.size())
    fail("wrong_type", "expected an array with an element " + std::to_string(i), field);
  std::vector<std::string> t = tokens_of(field);
  std::string index = "[";  // built in steps: GCC 12 warns falsely (-Wrestrict) on "[" + s + "]"
  index += std::to_string(i);
  index += ']';
  t.push_back(std::move(index));
  return {v[i], source_, std::move(t)};
}

double JsonReader::number(const std::string& field, std::optional<double> fallback) const {
  if (fallback && !has(field)) return *fallback;
  const json& v = raw(field);
  if (!v.is_number()) fail("wrong_type", type_error("a number", v), field);
  const double x = v.get<double>();
  if (!std::isfinite(x)) invalid("must be finite", field);
  return x;
}

double JsonReader::positive(const std::string& field, std::optional<double> fallback) const {
  const double v = number(field, fallback);
  if (!(v > 0)) invalid("must be positive, got " + json(v).dump(), field);
  return v;
}

std::int64_t JsonReader::integer(const std::string& field, std::int64_t lo, std::int64_t hi,
                                 std::optional<std::int64_t> fallback) const {
  if (fallback && !has(field)) return *fallback;
  const json& v = raw(field);
  const auto range = [&] {
    invalid("must be an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], got " + v.dump(), field);
  };
  if (v.is_number_unsigned() && v.get<std::uint64_t>() > std::uint64_t(INT64_MAX)) range();
  if (v.is_number_float() && v.get<double>() == std::floor(v.get<double>()) && std::abs(v.get<double>()) < 9e15) {
    const auto x = std::int64_t(v.get<double>());  // 3.0 is the integer 3, as JSON Schema has it
    if (x < lo || x > hi) range();
    return x;
  }
  if (!v.is_number_integer()) fail("wrong_type", type_error("an integer", v), field);
  const std::int64_t x = v.get<std::int64_t>();
  if (x < lo || x > hi) range();
  return x;
}

std::string JsonReader::string(const std::string& field, std::optional<std::string> fallback) const {
  if (fallback && !has(field)) return *fallback;
  const json& v = raw(field);
  if (!v.is_string()) fail("wrong_type", type_error("a string", v), field);
  return v.get<std::string>();
}

bool JsonReader::boolean(const std::string& field, std::optional<bool> fallback) const {
  if (fallback && !has(field)) return *fallback;
  const json& v = raw(field);
  if (!v.is_boolean()) fail("wrong_type", type_error("true or false", v), field);
  return v.get<bool>();
}

std::vector<double> JsonReader::numbers(const std::string& field, std::size_t n) const {
  const json& v = raw(field);
  if (!v.is_array() || v.size() != n ||
      !std::all_of(v.begin(), v.end(), [](const json& x) { return x.is_number() && std::isfinite(x.get<double>()); }))
    fail("wrong_type", "expected an array of " + std::to_string(n) + " numbers", field);
  std::vector<double> out;
  for (const json& x : v) out.push_back(x.get<double>());
  return out;
}

std::vector<std::string> JsonReader::strings(const std::string& field) const {
  const json& v = raw(field);
  if (!v.is_array() || !std::all_of(v.begin(), v.end(), [](const json& x) { return x.is_string(); }))
    fail("wrong_type", "expected an array of strings", field);
  std::vector<std::string> out;
  for (const json& x : v) out.push_back(x.get<std::string>());
  return out;
}

std::vector<std::string> JsonReader::keys() const {
  std::vector<std::string> out;
  for (auto it = j_.begin(); it != j_.end(); ++it) {
    known_.insert(it.key());
    out.push_back(it.key());
  }
  return out;
}

void JsonReader::done() const {
  for (auto it = j_.begin(); it != j_.end(); ++it)
    if (!known_.count(it.key())) {
      std::string names;
      for (const std::string& k : known_) names += (names.empty() ? "" : ", ") + k;
      fail("unknown_field", "unknown field" + (names.empty() ? std::string() : " (known here: " + names + ")"),
           it.key());
    }
}

}  // namespace aspectlab
