// Reading a JSON document field by field, strictly (docs/architecture.md, "Input"): a wrong type,
// a value out of range, a missing field, or a field the reader was never asked about is an error
// that names the source, the field's path and a stable code. Paths are written both ways: dotted
// for files ("programs[2].skill") and as an RFC 6901 pointer for HTTP ("/programs/2/skill").
// Scenes, models and REST bodies are all read with it, so every surface refuses the same way.
#pragma once
#include <cstdint>
#include <memory>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace aspectlab {

class JsonReadError : public std::runtime_error {
 public:
  // code: missing_field, wrong_type, invalid_value or unknown_field.
  JsonReadError(std::string source, std::string path, std::string pointer, std::string code, std::string message);
  const std::string& source() const { return source_; }
  const std::string& path() const { return path_; }        // "programs[2].skill"; empty for the document
  const std::string& pointer() const { return pointer_; }  // "/programs/2/skill"; empty for the document
  const std::string& code() const { return code_; }
  const std::string& message() const { return message_; }  // without the source and path

 private:
  std::string source_, path_, pointer_, code_, message_;
};

class JsonReader {
 public:
  // The document (or a value inside it) must be an object.
  JsonReader(const nlohmann::json& j, std::string source);
  JsonReader(nlohmann::json&&, std::string) = delete;  // it reads in place: the document must outlive it

  [[noreturn]] void fail(const std::string& code, const std::string& message, const std::string& field = "") const;
  [[noreturn]] void invalid(const std::string& message, const std::string& field = "") const {
    fail("invalid_value", message, field);
  }

  bool has(const std::string& field) const;                           // present and not null; the field counts as known
  const nlohmann::json& raw(const std::string& field) const;          // required
  JsonReader child(const std::string& field) const;                   // a required object
  std::size_t count(const std::string& field) const;                  // a required array's length
  JsonReader element(const std::string& field, std::size_t i) const;  // an object in an array
  std::string path(const std::string& field = "") const;
  std::string pointer(const std::string& field = "") const;

  double number(const std::string& field, std::optional<double> fallback = std::nullopt) const;
  double positive(const std::string& field, std::optional<double> fallback = std::nullopt) const;
  std::int64_t integer(const std::string& field, std::int64_t lo, std::int64_t hi,
                       std::optional<std::int64_t> fallback = std::nullopt) const;
  std::string string(const std::string& field, std::optional<std::string> fallback = std::nullopt) const;
  bool boolean(const std::string& field, std::optional<bool> fallback = std::nullopt) const;
  std::vector<double> numbers(const std::string& field, std::size_t n) const;  // exactly n numbers
  std::vector<std::string> strings(const std::string& field) const;
  // The object as a map: its keys, each then read as a field (all count as known).
  std::vector<std::string> keys() const;

  // Refuses the first field that was never read or asked about. Call after reading the object.
  void done() const;

 private:
  JsonReader(const nlohmann::json& j, std::shared_ptr<const std::string> source, std::vector<std::string> tokens);
  std::vector<std::string> tokens_of(const std::string& field) const;
  std::string type_error(const std::string& expected, const nlohmann::json& got) const;

  const nlohmann::json& j_;
  std::shared_ptr<const std::string> source_;
  std::vector<std::string> tokens_;  // the path from the document to this object; "[i]" for an index
  mutable std::set<std::string> known_;
};

}  // namespace aspectlab
