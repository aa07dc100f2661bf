// Test support for the server tests: a real `aspectlab serve` child process on a free
// loopback port with its own temporary database, and small synchronous HTTP and WebSocket
// clients (Boost.Beast) that talk to it.
#pragma once
#include <chrono>
#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

namespace aspectlab::testing {

class ServerProcess {
 public:
  // Starts the server on the given database (a fresh temporary one if empty: an SQLite file,
  // or with ASPECTLAB_TEST_STORE=postgresql a fresh database of the test cluster,
  // tests/support/postgres.hpp); with `max_open_files`, under that descriptor limit (as `ulimit -n`).
  explicit ServerProcess(std::filesystem::path db = {}, std::vector<std::string> extra_args = {},
                         int max_open_files = 0);
  ~ServerProcess();
  ServerProcess(const ServerProcess&) = delete;
  ServerProcess& operator=(const ServerProcess&) = delete;

  std::uint16_t port() const { return port_; }
  const std::string& db() const { return db_; }  // a file path or a postgresql:// URL
  const std::filesystem::path& dir() const { return dir_; }
  void kill_hard();  // SIGKILL: no shutdown, no cleanup
  // SIGTERM, then waits up to `patience` for the process to end; true if it did.
  bool terminate(std::chrono::milliseconds patience);
  bool alive() const;
  int pid() const { return pid_; }
  const std::string& login_path() const { return login_path_; }  // "/login?code=..." with --token

 private:
  std::filesystem::path dir_;
  std::string db_;
  int pid_ = -1;
  std::uint16_t port_ = 0;
  bool own_dir_ = false;
  std::string login_path_;
};

struct HttpResult {
  int status = 0;
  std::map<std::string, std::string> headers;  // lower-case names
  std::string body;
  nlohmann::json json() const { return nlohmann::json::parse(body); }
  std::string header(const std::string& n) const {
    auto it = headers.find(n);
    return it == headers.end() ? "" : it->second;
  }
};

HttpResult http(std::uint16_t port, const std::string& method, const std::string& target, const std::string& body = "",
                const std::string& content_type = "application/json");
// Sends bytes as they are and returns what the server answers before closing.
std::string raw_http(std::uint16_t port, const std::string& request);

// Polls a task until it leaves QUEUED/RUNNING (or the timeout passes).
nlohmann::json wait_task(std::uint16_t port, std::int64_t id, std::chrono::seconds timeout = std::chrono::seconds(30));

struct WsFrame {
  bool binary = false;
  std::string data;
};

class WsTestClient {
 public:
  // Offers the given subprotocols; throws if the handshake fails.
  WsTestClient(std::uint16_t port, const std::vector<std::string>& subprotocols, int receive_buffer = 0);
  ~WsTestClient();
  std::string subprotocol() const;
  void send_text(const std::string& s);
  // Next frame, or nullopt on timeout (after which the connection is no longer usable).
  // Throws if the connection fails.
  std::optional<WsFrame> read(std::chrono::milliseconds timeout = std::chrono::milliseconds(5000));
  nlohmann::json read_json(std::chrono::milliseconds timeout = std::chrono::milliseconds(5000));

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

struct DataFrame {
  std::uint32_t subscription = 0;
  std::uint64_t time_ns = 0;
  nlohmann::json payload;
};
DataFrame decode_data(const std::string& frame);

// A test suite whose tests share one server process (started once for the suite).
template <class Suite>
class SharedServerTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { server_ = new ServerProcess(); }
  static void TearDownTestSuite() {
    delete server_;
    server_ = nullptr;
  }
  static std::uint16_t port() { return server_->port(); }
  static nlohmann::json start(const nlohmann::json& body) {
    const HttpResult r = http(port(), "POST", "/api/v1/tasks", body.dump());
    EXPECT_EQ(r.status, 202) << r.body;
    return r.json();
  }
  static inline ServerProcess* server_ = nullptr;
};

}  // namespace aspectlab::testing
