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
  int threads = 2;            // network threads: reading, writing, static files, /healthz
  int handler_threads = 0;    // REST handlers (SQLite and JSON), off the network threads; 0: one per core
  std::size_t body_limit = 64 * 1024;
  // Open connections (HTTP and WebSocket); 0: the descriptor limit less a reserve. At the cap
  // the longest-idle HTTP connection is closed to make room.
  std::size_t max_connections = 0;
  std::size_t client_queue_frames = 256;
  std::size_t client_queue_bytes = 4 * 1024 * 1024;
  // A WebSocket client whose queue stays over its limits this long (it does not read) is closed.
  int slow_client_timeout_ms = 10'000;
  // Messages a WebSocket client may send: a burst of this many, refilled at this rate per second.
  int client_message_burst = 100;
  int client_messages_per_second = 20;
  std::vector<std::string> allowed_hosts;  // beyond the loopback names and the bound address (site_policy.hpp)
  std::string session_id;                  // Foxglove's sessionId, one per server run; made at start when empty
  std::string token;                       // when set, every request but /healthz carries it (access_gate.hpp)
};

class NetServer {
 public:
  NetServer(const NetConfig& config, const Api& api, ChannelHub& hub);
  ~NetServer();
  std::uint16_t port() const;  // the bound port
  // With a token: the code of a one-time login link (/login?code=...), else empty.
  std::string issue_login_code() const;
  // Serves until stop() or SIGINT/SIGTERM; `ready` runs once the port is bound.
  void run(const std::function<void(std::uint16_t)>& ready = {});
  void stop();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace aspectlab::server
