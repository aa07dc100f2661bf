// The network front: one port for everything — HTTP (REST, static files, /healthz) handed
// to Api, and WebSocket upgrades at /ws speaking the Foxglove protocol through ChannelHub.
// Built on Boost.Beast; this header keeps Beast out of the rest of the code.
#pragma once
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace aspectlab::server {

class Api;
class ChannelHub;

struct NetConfig {
  std::string host = "127.0.0.1";
  std::uint16_t port = 8080;  // 0 picks a free port
  int threads = 2;
  std::size_t body_limit = 64 * 1024;
  std::size_t client_queue_frames = 256;
  std::size_t client_queue_bytes = 4 * 1024 * 1024;
  std::vector<std::string> allowed_hosts;
  std::string session_id;  // Foxglove's sessionId, one per server run; made at start when empty  // beyond the loopback
                           // names and the bound address (server/site_policy.hpp)
};

class NetServer {
 public:
  NetServer(const NetConfig& config, const Api& api, ChannelHub& hub);
  ~NetServer();
  std::uint16_t port() const;  // the bound port
  // Serves until stop() or SIGINT/SIGTERM; `ready` runs once the port is bound.
  void run(const std::function<void(std::uint16_t)>& ready = {});
  void stop();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace aspectlab::server
