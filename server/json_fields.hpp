// Reading a JSON request body field by field: every problem becomes an ApiError whose
// code is stable (missing_field, wrong_type, invalid_value, unknown_field) and whose pointer
// names the field (RFC 6901).
#pragma once
#include <cmath>
#include <cstdint>
#include <optional>
#include <set>
#include <string>

#include <nlohmann/json.hpp>

#include "server/problem.hpp"

namespace aspectlab::server {

class JsonFields {
 public:
  explicit JsonFields(const nlohmann::json& body) : body_(body) {
    if (!body.is_object())
      throw ApiError(422, "wrong_type", std::string("the body must be a JSON object, got ") + body.type_name(), "");
  }

  std::optional<std::string> string(const char* name) {
    const nlohmann::json* v = take(name);
    if (!v) return std::nullopt;
    if (!v->is_string()) wrong(name, "a string", *v);
    return v->get<std::string>();
  }
  std::string required_string(const char* name) {
    auto s = string(name);
    if (!s) throw ApiError(422, "missing_field", std::string("field '") + name + "' is required", pointer(name));
    return *s;
  }
  std::optional<std::int64_t> integer(const char* name, std::int64_t lo, std::int64_t hi) {
    const nlohmann::json* v = take(name);
    if (!v) return std::nullopt;
    if (!v->is_number_integer()) wrong(name, "an integer", *v);
    if (v->is_number_unsigned() && v->get<std::uint64_t>() > std::uint64_t(INT64_MAX)) out_of_range(name, lo, hi, *v);
    const std::int64_t x = v->get<std::int64_t>();
    if (x < lo || x > hi) out_of_range(name, lo, hi, *v);
    return x;
  }
  std::optional<double> number(const char* name, double lo, double hi) {
    const nlohmann::json* v = take(name);
    if (!v) return std::nullopt;
    if (!v->is_number()) wrong(name, "a number", *v);
    const double x = v->get<double>();
    if (!std::isfinite(x) || x < lo || x > hi)
      throw ApiError(422, "invalid_value",
                     std::string("field '") + name + "' must be in [" + std::to_string(lo) + ", " + std::to_string(hi) +
                         "], got " + v->dump(),
                     pointer(name));
    return x;
  }
  // Call after reading every known field.
  void no_other_fields() const {
    for (auto it = body_.begin(); it != body_.end(); ++it)
      if (!seen_.count(it.key()))
        throw ApiError(422, "unknown_field", "field '" + it.key() + "' is not part of this request", pointer(it.key()));
  }

  static std::string pointer(const std::string& name) {
    std::string p = "/";
    for (char c : name) p += c == '~' ? "~0" : c == '/' ? "~1" : std::string(1, c);
    return p;
  }

 private:
  const nlohmann::json* take(const char* name) {
    seen_.insert(name);
    auto it = body_.find(name);
    if (it == body_.end() || it->is_null()) return nullptr;
    return &*it;
  }
  [[noreturn]] void wrong(const char* name, const char* expected, const nlohmann::json& v) const {
    throw ApiError(422, "wrong_type",
                   std::string("field '") + name + "' must be " + expected + ", got " + v.type_name(), pointer(name));
  }
  [[noreturn]] void out_of_range(const char* name, std::int64_t lo, std::int64_t hi, const nlohmann::json& v) const {
    throw ApiError(422, "invalid_value",
                   std::string("field '") + name + "' must be an integer in [" + std::to_string(lo) + ", " +
                       std::to_string(hi) + "], got " + v.dump(),
                   pointer(name));
  }

  const nlohmann::json& body_;
  std::set<std::string> seen_;
};

}  // namespace aspectlab::server
