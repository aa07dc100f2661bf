// JSON as the server sends it (HTTP bodies, problem+json, WebSocket frames). Text that is not
// UTF-8 is sent with U+FFFD in its place instead of throwing: a reply can always be written.
#pragma once
#include <string>

#include <nlohmann/json.hpp>

namespace aspectlab::server {

inline std::string wire_json(const nlohmann::json& j) {
  return j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

}  // namespace aspectlab::server
