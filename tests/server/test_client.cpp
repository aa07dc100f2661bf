#include "test_client.hpp"

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>
#include <algorithm>
#include <csignal>
#include <cstdio>
#include <stdexcept>
#include <thread>
#include <utility>

#include <boost/asio.hpp>

#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <boost/beast/websocket.hpp>
#include "../support/postgres.hpp"

namespace aspectlab::testing {

namespace beast = boost::beast;
namespace http_ns = beast::http;
namespace websocket = beast::websocket;
namespace net = boost::asio;
using tcp = net::ip::tcp;
namespace fs = std::filesystem;

namespace {

// A fresh store for a test server: the given file, or a fresh PostgreSQL database when the
// suite runs against that backend.
std::string fresh_store(const fs::path& file, int counter) {
  const char* backend = std::getenv("ASPECTLAB_TEST_STORE");
  if (!backend || std::string(backend) != "postgresql") return file.string();
  const auto cluster = postgres_for_tests();
  if (!cluster) throw std::runtime_error("ASPECTLAB_TEST_STORE=postgresql needs ASPECTLAB_TEST_POSTGRES");
  return fresh_postgres_database(*cluster, "server_" + std::to_string(counter));
}

}  // namespace

ServerProcess::ServerProcess(fs::path db, std::vector<std::string> extra, int max_open_files) {
  static int counter = 0;
  dir_ = fs::temp_directory_path() /
         ("aspectlab-server-test-" + std::to_string(getpid()) + "-" + std::to_string(++counter));
  fs::create_directories(dir_ / "web" / "assets");
  own_dir_ = true;
  db_ = db.empty() ? fresh_store(dir_ / "lab.db", counter) : db.string();
  {
    std::FILE* f = std::fopen((dir_ / "web" / "index.html").c_str(), "w");
    std::fputs("<!doctype html><title>t</title>", f);
    std::fclose(f);
  }
  {
    std::FILE* f = std::fopen((dir_ / "web" / "assets" / "app-1234.js").c_str(), "w");
    std::fputs("console.log(1)", f);
    std::fclose(f);
  }

  int out[2];
  if (pipe(out) != 0) throw std::runtime_error("pipe");
  std::vector<std::string> args = {ASPECTLAB_BINARY, "serve",
                                   "--port",         "0",
                                   "--db",           db_,
                                   "--web",          (dir_ / "web").string(),
                                   "--data",         std::string(ASPECTLAB_SOURCE_DIR) + "/data"};
  args.insert(args.end(), extra.begin(), extra.end());
  pid_ = fork();
  if (pid_ == 0) {
    if (max_open_files > 0) {
      const rlimit r{rlim_t(max_open_files), rlim_t(max_open_files)};
      setrlimit(RLIMIT_NOFILE, &r);
    }
    dup2(out[1], STDOUT_FILENO);
    close(out[0]);
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    execv(argv[0], argv.data());
    _exit(127);
  }
  close(out[1]);
  // The server prints "aspectlab serving on http://HOST:PORT ..." once it listens.
  std::string line;
  char c;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(20);
  while (std::chrono::steady_clock::now() < deadline && read(out[0], &c, 1) == 1) {
    if (c == '\n') break;
    line += c;
  }
  // With a token, a login link follows on the next line: read it before closing the pipe.
  if (std::find(extra.begin(), extra.end(), "--token") != extra.end()) {
    std::string next;
    while (std::chrono::steady_clock::now() < deadline && read(out[0], &c, 1) == 1 && c != '\n') next += c;
    const auto at = next.find("/login?code=");
    if (at != std::string::npos) login_path_ = next.substr(at);
  }
  close(out[0]);
  const auto p = line.find("http://127.0.0.1:");
  if (p == std::string::npos) throw std::runtime_error("server did not start: '" + line + "'");
  port_ = std::uint16_t(std::stoi(line.substr(p + 17)));
}

ServerProcess::~ServerProcess() {
  if (pid_ > 0) {
    kill(pid_, SIGTERM);
    int status;
    for (int i = 0; i < 100 && waitpid(pid_, &status, WNOHANG) == 0; ++i)
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    kill(pid_, SIGKILL);
    waitpid(pid_, &status, 0);
  }
  if (own_dir_) {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }
}

void ServerProcess::kill_hard() {
  kill(pid_, SIGKILL);
  waitpid(pid_, nullptr, 0);
  pid_ = -1;
}

bool ServerProcess::terminate(std::chrono::milliseconds patience) {
  kill(pid_, SIGTERM);
  const auto until = std::chrono::steady_clock::now() + patience;
  int status;
  while (waitpid(pid_, &status, WNOHANG) == 0) {
    if (std::chrono::steady_clock::now() > until) return false;  // the destructor kills it
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  pid_ = -1;
  return true;
}

bool ServerProcess::alive() const { return pid_ > 0 && kill(pid_, 0) == 0; }

HttpResult http(std::uint16_t port, const std::string& method, const std::string& target, const std::string& body,
                const std::string& content_type) {
  net::io_context ioc;
  beast::tcp_stream stream(ioc);
  stream.connect(tcp::endpoint(net::ip::make_address("127.0.0.1"), port));
  http_ns::request<http_ns::string_body> req{http_ns::string_to_verb(method), target, 11};
  req.set(http_ns::field::host, "127.0.0.1");
  if (!body.empty() || method == "POST") {
    if (!content_type.empty()) req.set(http_ns::field::content_type, content_type);
    req.body() = body;
    req.prepare_payload();
  }
  http_ns::write(stream, req);
  beast::flat_buffer buf;
  http_ns::response_parser<http_ns::string_body> parser;
  parser.body_limit(64 * 1024 * 1024);
  if (method == "HEAD") parser.skip(true);
  http_ns::read(stream, buf, parser);
  auto res = parser.release();
  HttpResult r;
  r.status = int(res.result_int());
  for (const auto& f : res) {
    std::string n(f.name_string());
    for (char& ch : n) ch = char(std::tolower(static_cast<unsigned char>(ch)));
    r.headers[n] = std::string(f.value());
  }
  r.body = res.body();
  beast::error_code ec;
  stream.socket().shutdown(tcp::socket::shutdown_both, ec);
  return r;
}

std::string raw_http(std::uint16_t port, const std::string& request) {
  net::io_context ioc;
  tcp::socket s(ioc);
  s.connect(tcp::endpoint(net::ip::make_address("127.0.0.1"), port));
  beast::error_code ec;
  net::write(s, net::buffer(request), ec);  // the server may answer (and stop reading) before all is sent
  std::string out;
  char buf[4096];
  for (;;) {
    const std::size_t n = s.read_some(net::buffer(buf), ec);
    if (ec) break;
    out.append(buf, n);
  }
  return out;
}

nlohmann::json wait_task(std::uint16_t port, std::int64_t id, std::chrono::seconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  nlohmann::json t;
  while (std::chrono::steady_clock::now() < deadline) {
    t = http(port, "GET", "/api/v1/tasks/" + std::to_string(id)).json();
    if (t["status"] != "QUEUED" && t["status"] != "RUNNING") return t;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return t;
}

struct WsTestClient::Impl {
  net::io_context ioc;
  websocket::stream<tcp::socket> ws{ioc};
  beast::flat_buffer buf;
  std::string protocol;
};

WsTestClient::WsTestClient(std::uint16_t port, const std::vector<std::string>& subprotocols, int receive_buffer)
    : impl_(std::make_unique<Impl>()) {
  auto& sock = impl_->ws.next_layer();
  sock.open(tcp::v4());
  if (receive_buffer > 0) sock.set_option(net::socket_base::receive_buffer_size(receive_buffer));
  sock.connect(tcp::endpoint(net::ip::make_address("127.0.0.1"), port));
  std::string offer;
  for (const auto& p : subprotocols) offer += (offer.empty() ? "" : ", ") + p;
  impl_->ws.set_option(websocket::stream_base::decorator([offer](websocket::request_type& req) {
    if (!offer.empty()) req.set(http_ns::field::sec_websocket_protocol, offer);
  }));
  websocket::response_type res;
  impl_->ws.handshake(res, "127.0.0.1", "/ws");
  impl_->protocol = std::string(res[http_ns::field::sec_websocket_protocol]);
}

WsTestClient::~WsTestClient() {
  beast::error_code ec;
  impl_->ws.next_layer().close(ec);
}

std::string WsTestClient::subprotocol() const { return impl_->protocol; }

void WsTestClient::send_text(const std::string& s) {
  impl_->ws.text(true);
  impl_->ws.write(net::buffer(s));
}

std::optional<WsFrame> WsTestClient::read(std::chrono::milliseconds timeout) {
  // A blocking read bounded by a timer on a second thread: simple and enough for tests.
  std::optional<WsFrame> out;
  beast::error_code ec;
  impl_->buf.consume(impl_->buf.size());
  impl_->ws.async_read(impl_->buf, [&](beast::error_code e, std::size_t) { ec = e; });
  impl_->ioc.restart();
  impl_->ioc.run_for(timeout);
  if (!impl_->ioc.stopped()) {
    impl_->ws.next_layer().cancel();
    impl_->ioc.restart();
    impl_->ioc.run();
    return std::nullopt;
  }
  if (ec) throw std::runtime_error("WebSocket read failed: " + ec.message());
  return WsFrame{impl_->ws.got_binary(), beast::buffers_to_string(impl_->buf.data())};
}

nlohmann::json WsTestClient::read_json(std::chrono::milliseconds timeout) {
  auto f = read(timeout);
  if (!f) throw std::runtime_error("timed out waiting for a WebSocket frame");
  if (f->binary) throw std::runtime_error("expected a text frame");
  return nlohmann::json::parse(f->data);
}

DataFrame decode_data(const std::string& f) {
  if (f.size() < 13 || std::uint8_t(f[0]) != 0x01) throw std::runtime_error("not a Message Data frame");
  DataFrame d;
  for (int i = 0; i < 4; ++i) d.subscription |= std::uint32_t(std::uint8_t(f[std::size_t(1 + i)])) << (8 * i);
  for (int i = 0; i < 8; ++i) d.time_ns |= std::uint64_t(std::uint8_t(f[std::size_t(5 + i)])) << (8 * i);
  d.payload = nlohmann::json::parse(f.substr(13));
  return d;
}

}  // namespace aspectlab::testing
