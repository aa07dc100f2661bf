// API errors as RFC 9457 problem details (application/problem+json) with a stable `code`
// that clients can switch on; `title` is fixed per code, `detail` says what and where.
#pragma once
#include <map>
#include <stdexcept>
#include <string>

#include <nlohmann/json.hpp>

#include "server/http_types.hpp"

namespace aspectlab::server {

class ApiError : public std::runtime_error {
 public:
  ApiError(int status, std::string code, const std::string& detail, std::string pointer = {})
      : std::runtime_error(detail), status_(status), code_(std::move(code)), pointer_(std::move(pointer)) {}
  int status() const { return status_; }
  const std::string& code() const { return code_; }
  const std::string& pointer() const { return pointer_; }  // JSON pointer of the offending field, if any

 private:
  int status_;
  std::string code_;
  std::string pointer_;
};

// Every stable code this server uses, with what it means (the `code` is what clients match on).
const std::map<std::string, std::string>& problem_codes();
std::string status_phrase(int status);
nlohmann::json problem_json(int status, const std::string& code, const std::string& detail,
                            const std::string& pointer = {}, const std::string& instance = {});
HttpResponse problem_response(const ApiError& e, const std::string& instance = {});

}  // namespace aspectlab::server
