#include "server/problem.hpp"
#include "server/wire_json.hpp"

namespace aspectlab::server {

const std::map<std::string, std::string>& problem_codes() {
  static const std::map<std::string, std::string> codes = {
      {"malformed_json", "The request body is not valid JSON"},
      {"unsupported_media_type", "The request body must be application/json"},
      {"unknown_field", "The request has a field this API does not know"},
      {"missing_field", "A required field is missing"},
      {"wrong_type", "A field has the wrong type"},
      {"invalid_value", "A field has a value out of range"},
      {"unknown_kind", "Unknown task kind"},
      {"unknown_scenario", "Unknown scenario"},
      {"unknown_planner", "Unknown planner"},
      {"unknown_filter", "Unknown belief filter"},
      {"unknown_object", "Unknown object"},
      {"unknown_world", "Unknown world"},
      {"no_scene", "The scenario has no scene to simulate"},
      {"unknown_experiment", "Unknown experiment"},
      {"unknown_parameter", "Unknown query parameter"},
      {"invalid_parameter", "Invalid query parameter"},
      {"invalid_page_token", "Invalid page token"},
      {"not_found", "Not found"},
      {"method_not_allowed", "Method not allowed"},
      {"payload_too_large", "Request body too large"},
      {"bad_request", "Bad request"},
      {"task_not_cancellable", "The task has already ended"},
      {"queue_full", "Too many tasks are waiting"},
      {"missing_host", "The request has no Host header"},
      {"interrupted", "The server stopped while the task ran"},
      {"unknown_model", "Unknown model"},
      {"misdirected_request", "The request names another host"},
      {"origin_not_allowed", "Requests from another site are refused"},
      {"unauthorized", "The request does not carry this server's token"},
      {"internal_error", "Internal server error"},
  };
  return codes;
}

// RFC 9457: with type about:blank, the title is the status code's phrase (RFC 9110).
std::string status_phrase(int status) {
  static const std::map<int, std::string> phrases = {{400, "Bad Request"},
                                                     {401, "Unauthorized"},
                                                     {403, "Forbidden"},
                                                     {404, "Not Found"},
                                                     {405, "Method Not Allowed"},
                                                     {409, "Conflict"},
                                                     {413, "Content Too Large"},
                                                     {415, "Unsupported Media Type"},
                                                     {421, "Misdirected Request"},
                                                     {422, "Unprocessable Content"},
                                                     {429, "Too Many Requests"},
                                                     {431, "Request Header Fields Too Large"},
                                                     {500, "Internal Server Error"},
                                                     {503, "Service Unavailable"}};
  auto it = phrases.find(status);
  return it == phrases.end() ? "Error" : it->second;
}

nlohmann::json problem_json(int status, const std::string& code, const std::string& detail, const std::string& pointer,
                            const std::string& instance) {
  nlohmann::json j = {{"type", "about:blank"},
                      {"status", status},
                      {"title", status_phrase(status)},
                      {"detail", detail},
                      {"code", code}};
  if (!pointer.empty()) j["pointer"] = pointer;
  if (!instance.empty()) j["instance"] = instance;
  return j;
}

HttpResponse problem_response(const ApiError& e, const std::string& instance) {
  HttpResponse r;
  r.status = e.status();
  r.content_type = "application/problem+json";
  r.body = wire_json(problem_json(e.status(), e.code(), e.what(), e.pointer(), instance));
  return r;
}

}  // namespace aspectlab::server
