// Reading a JSON request body field by field with the lab's one strict reader
// (core/util/json_reader.hpp): every problem becomes an ApiError (422) whose code is stable
// (missing_field, wrong_type, invalid_value, unknown_field) and whose pointer names the field
// (RFC 6901). A null field counts as absent.
#pragma once
#include <cstdint>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "core/util/json_reader.hpp"
#include "server/problem.hpp"

namespace aspectlab::server {

// Runs a read, turning the reader's error into the API's.
template <class F>
decltype(auto) read_or_422(const F& read) {
  try {
    return read();
  } catch (const JsonReadError& e) {
    const std::string field = e.path().empty() ? "" : "field '" + e.path() + "': ";
    throw ApiError(422, e.code(), field + e.message(), e.pointer());
  }
}

class JsonFields {
 public:
  explicit JsonFields(const nlohmann::json& body)
      : reader_(read_or_422([&] { return JsonReader(body, "the request body"); })) {}

  std::optional<std::string> string(const char* name) const {
    return read_or_422([&]() -> std::optional<std::string> {
      if (!reader_.has(name)) return std::nullopt;
      return reader_.string(name);
    });
  }
  std::string required_string(const char* name) const {
    return read_or_422([&] { return reader_.string(name); });
  }
  std::optional<std::int64_t> integer(const char* name, std::int64_t lo, std::int64_t hi) const {
    return read_or_422([&]() -> std::optional<std::int64_t> {
      if (!reader_.has(name)) return std::nullopt;
      return reader_.integer(name, lo, hi);
    });
  }
  std::optional<double> number(const char* name, double lo, double hi) const {
    return read_or_422([&]() -> std::optional<double> {
      if (!reader_.has(name)) return std::nullopt;
      const double x = reader_.number(name);
      if (x < lo || x > hi)
        reader_.invalid("must be in [" + nlohmann::json(lo).dump() + ", " + nlohmann::json(hi).dump() + "], got " +
                            nlohmann::json(x).dump(),
                        name);
      return x;
    });
  }
  // Call after reading every known field.
  void no_other_fields() const {
    read_or_422([&] {
      reader_.done();
      return 0;
    });
  }

 private:
  JsonReader reader_;
};

}  // namespace aspectlab::server
