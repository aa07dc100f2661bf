// The live channels behind /ws: each channel has a topic and a JSON Schema, keeps its last
// message (a new subscriber gets it at once), and fans published messages out to its
// subscribers' bounded send queues. Publishing never blocks on a client.
#pragma once
#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "server/foxglove.hpp"
#include "server/send_queue.hpp"

namespace aspectlab::server {

// A connected WebSocket client as the hub sees it; deliver() must not block.
class WsClient {
 public:
  virtual ~WsClient() = default;
  virtual void deliver(OutFrame frame) = 0;
};

struct ChannelSpec {
  std::string topic;
  std::string schema_name;
  nlohmann::json schema;
  bool droppable = false;  // only the newest message matters (e.g. /belief)
};

// A client subscribes to a handful of channels; a cap keeps one client from making every
// publish (and every subscribe, which checks its ids) cost the others.
inline constexpr std::size_t kMaxSubscriptionsPerClient = 64;

class ChannelHub {
 public:
  explicit ChannelHub(const std::vector<ChannelSpec>& specs);

  const std::vector<foxglove::ChannelInfo>& channels() const { return infos_; }
  void publish(const std::string& topic, const nlohmann::json& message);

  // Errors (unknown channel, duplicate subscription id) come back as a message for a status reply.
  std::optional<std::string> subscribe(const std::shared_ptr<WsClient>& c, std::uint32_t sub_id,
                                       std::uint32_t channel_id);
  void unsubscribe(const WsClient* c, std::uint32_t sub_id);
  void remove(const WsClient* c);

 private:
  struct Subscription {
    std::weak_ptr<WsClient> client;
    const WsClient* key;
    std::uint32_t id;
  };
  struct Channel {
    foxglove::ChannelInfo info;
    bool droppable;
    std::optional<std::pair<std::uint64_t, std::shared_ptr<const std::string>>> last;  // time, payload
    std::vector<Subscription> subs;
  };
  Channel* find(std::uint32_t id);

  mutable std::mutex mutex_;
  std::vector<Channel> channels_;
  std::vector<foxglove::ChannelInfo> infos_;
};

// The channels of this server, with their schemas.
std::vector<ChannelSpec> lab_channels();
std::uint64_t now_ns();

}  // namespace aspectlab::server
