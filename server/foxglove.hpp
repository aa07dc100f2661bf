// The Foxglove WebSocket protocol (v1 semantics), the parts this server speaks: JSON
// control messages (serverInfo, advertise, status; client subscribe/unsubscribe) and the
// binary Message Data frame: opcode 0x01, u32 subscription id, u64 log time in ns, payload
// (little-endian). Both subprotocol names are accepted and the one offered is echoed.
#pragma once
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

namespace aspectlab::server::foxglove {

inline constexpr std::string_view kSubprotocolV1 = "foxglove.websocket.v1";
inline constexpr std::string_view kSubprotocolSdk = "foxglove.sdk.v1";
inline constexpr std::uint8_t kMessageData = 0x01;

// The first subprotocol in a Sec-WebSocket-Protocol header this server accepts.
std::optional<std::string> choose_subprotocol(std::string_view header);

struct ChannelInfo {
  std::uint32_t id = 0;
  std::string topic;
  std::string schema_name;
  nlohmann::json schema;  // JSON Schema of the payload
};

enum class StatusLevel { Info = 0, Warning = 1, Error = 2 };

nlohmann::json server_info(const std::string& session_id);
nlohmann::json advertise(const std::vector<ChannelInfo>& channels);
nlohmann::json status(StatusLevel level, const std::string& message, const std::string& id = {});
// A Message Data frame's first 13 bytes (opcode, subscription, time); the payload, shared by
// every subscriber, is sent after it.
std::string message_data_header(std::uint32_t subscription_id, std::uint64_t log_time_ns);

struct Subscribe {
  std::vector<std::pair<std::uint32_t, std::uint32_t>> subscriptions;  // (subscription id, channel id)
};
struct Unsubscribe {
  std::vector<std::uint32_t> subscription_ids;
};
struct ClientMessage {
  std::optional<Subscribe> subscribe;
  std::optional<Unsubscribe> unsubscribe;
  std::string op;  // for an op this server does not handle
};
// Throws std::invalid_argument with a message naming the field.
ClientMessage parse_client_message(std::string_view text);

}  // namespace aspectlab::server::foxglove
