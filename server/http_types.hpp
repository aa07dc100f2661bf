// Plain HTTP request and response values, so routing and the REST handlers compile and
// test without Beast; only server/net.cpp converts to and from Beast's types.
#pragma once
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace aspectlab::server {

struct HttpRequest {
  std::string method;                          // "GET", "POST", ...
  std::string target;                          // path and query, as sent
  std::map<std::string, std::string> headers;  // lower-case names
  std::string body;

  std::string header(const std::string& lower_name) const {
    auto it = headers.find(lower_name);
    return it == headers.end() ? std::string() : it->second;
  }
};

struct HttpResponse {
  int status = 200;
  std::string content_type = "application/json";
  std::vector<std::pair<std::string, std::string>> headers;
  std::string body;
  // When set, the body instead of `body`: shared, not copied (a cached file).
  std::shared_ptr<const std::string> shared_body;
  std::size_t body_size() const { return shared_body ? shared_body->size() : body.size(); }
};

// Path and decoded query parameters of a target; throws std::invalid_argument on bad escapes
// and on escapes that decode to bytes that are not UTF-8.
struct ParsedTarget {
  std::string path;
  std::vector<std::pair<std::string, std::string>> query;
};
ParsedTarget parse_target(const std::string& target);
// True for "application/json" with any parameters, in any letter case ("Application/JSON; charset=utf-8").
bool is_json_media_type(const std::string& content_type);
std::string url_decode(const std::string& s);

}  // namespace aspectlab::server
