#include "server/foxglove.hpp"

#include <stdexcept>

namespace aspectlab::server::foxglove {

using nlohmann::json;

std::optional<std::string> choose_subprotocol(std::string_view header) {
  std::size_t start = 0;
  while (start < header.size()) {
    std::size_t comma = header.find(',', start);
    std::string_view tok =
        header.substr(start, comma == std::string_view::npos ? std::string_view::npos : comma - start);
    while (!tok.empty() && (tok.front() == ' ' || tok.front() == '\t')) tok.remove_prefix(1);
    while (!tok.empty() && (tok.back() == ' ' || tok.back() == '\t')) tok.remove_suffix(1);
    if (tok == kSubprotocolV1 || tok == kSubprotocolSdk) return std::string(tok);
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  return std::nullopt;
}

json server_info(const std::string& session_id) {
  return {{"op", "serverInfo"},
          {"name", "aspectlab"},
          {"capabilities", json::array()},
          {"supportedEncodings", json::array()},
          {"metadata", {{"product", "aspectlab"}}},
          {"sessionId", session_id}};
}

json advertise(const std::vector<ChannelInfo>& channels) {
  json list = json::array();
  for (const ChannelInfo& c : channels)
    list.push_back({{"id", c.id},
                    {"topic", c.topic},
                    {"encoding", "json"},
                    {"schemaName", c.schema_name},
                    {"schema", c.schema.dump()},
                    {"schemaEncoding", "jsonschema"}});
  return {{"op", "advertise"}, {"channels", list}};
}

json status(StatusLevel level, const std::string& message, const std::string& id) {
  json j = {{"op", "status"}, {"level", int(level)}, {"message", message}};
  if (!id.empty()) j["id"] = id;
  return j;
}

std::string message_data_header(std::uint32_t sub, std::uint64_t t) {
  std::string out(13, '\0');
  out[0] = char(kMessageData);
  for (int i = 0; i < 4; ++i) out[std::size_t(1 + i)] = char((sub >> (8 * i)) & 0xff);
  for (int i = 0; i < 8; ++i) out[std::size_t(5 + i)] = char((t >> (8 * i)) & 0xff);
  return out;
}

namespace {

std::uint32_t u32_field(const json& j, const char* key, const std::string& where) {
  auto it = j.find(key);
  if (it == j.end()) throw std::invalid_argument(where + "." + key + ": missing");
  if (!it->is_number_unsigned() || it->get<std::uint64_t>() > 0xffffffffULL)
    throw std::invalid_argument(where + "." + key + ": expected an unsigned 32-bit integer");
  return it->get<std::uint32_t>();
}

}  // namespace

ClientMessage parse_client_message(std::string_view text) {
  json j = json::parse(text, nullptr, false);
  if (j.is_discarded()) throw std::invalid_argument("message is not valid JSON");
  if (!j.is_object()) throw std::invalid_argument("message is not a JSON object");
  auto op = j.find("op");
  if (op == j.end() || !op->is_string()) throw std::invalid_argument("op: missing or not a string");
  ClientMessage m;
  m.op = op->get<std::string>();
  if (m.op == "subscribe") {
    auto subs = j.find("subscriptions");
    if (subs == j.end() || !subs->is_array()) throw std::invalid_argument("subscriptions: expected an array");
    Subscribe s;
    for (std::size_t i = 0; i < subs->size(); ++i) {
      const json& e = (*subs)[i];
      const std::string where = "subscriptions[" + std::to_string(i) + "]";
      if (!e.is_object()) throw std::invalid_argument(where + ": expected an object");
      s.subscriptions.emplace_back(u32_field(e, "id", where), u32_field(e, "channelId", where));
    }
    m.subscribe = std::move(s);
  } else if (m.op == "unsubscribe") {
    auto ids = j.find("subscriptionIds");
    if (ids == j.end() || !ids->is_array()) throw std::invalid_argument("subscriptionIds: expected an array");
    Unsubscribe u;
    for (std::size_t i = 0; i < ids->size(); ++i) {
      const json& e = (*ids)[i];
      if (!e.is_number_unsigned() || e.get<std::uint64_t>() > 0xffffffffULL)
        throw std::invalid_argument("subscriptionIds[" + std::to_string(i) + "]: expected an unsigned 32-bit integer");
      u.subscription_ids.push_back(e.get<std::uint32_t>());
    }
    m.unsubscribe = std::move(u);
  }
  return m;
}

}  // namespace aspectlab::server::foxglove
