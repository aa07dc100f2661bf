#include "server/net.hpp"

#include <sys/resource.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <list>
#include <mutex>
#include <random>
#include <thread>
#include <utility>  // before Asio: Boost 1.74 awaitable.hpp uses std::exchange
#include <vector>

#include <spdlog/spdlog.h>
#include <boost/asio.hpp>
#include <boost/asio/signal_set.hpp>
#include <boost/asio/thread_pool.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <boost/beast/websocket.hpp>

#include "server/access_gate.hpp"
#include "server/api.hpp"
#include "server/channel_hub.hpp"
#include "server/foxglove.hpp"
#include "server/problem.hpp"
#include "server/site_policy.hpp"
#include "server/wire_json.hpp"

namespace aspectlab::server {

namespace beast = boost::beast;
namespace http = beast::http;
namespace websocket = beast::websocket;
namespace net = boost::asio;
using tcp = net::ip::tcp;
using nlohmann::json;

namespace {

// A response on its way out: Beast's view of it points into the body it keeps alive.
struct Outgoing {
  HttpResponse r;
  http::response<http::span_body<const char>> res;

  Outgoing(HttpResponse resp, unsigned version, bool keep_alive, bool head) : r(std::move(resp)) {
    res.version(version);
    res.result(static_cast<http::status>(r.status));
    res.set(http::field::server, "aspectlab");
    res.set(http::field::content_type, r.content_type);
    for (const auto& [k, v] : r.headers) res.set(k, v);
    res.keep_alive(keep_alive);
    const std::string& body = r.shared_body ? *r.shared_body : r.body;
    res.body() = {body.data(), body.size()};
    res.prepare_payload();
    if (head) res.body() = {};  // GET's headers, Content-Length included, and no body
  }
};

// Says at most once a second what the server does under pressure (a flood must not flood the log).
class RateLimitedWarning {
 public:
  template <class... A>
  void operator()(spdlog::format_string_t<A...> fmt, A&&... args) {
    const auto now = std::chrono::steady_clock::now();
    std::lock_guard lock(mutex_);
    ++count_;
    if (now - last_ < std::chrono::seconds(1)) return;
    last_ = now;
    spdlog::warn("{} (x{} in the last second or so)", fmt::format(fmt, std::forward<A>(args)...), count_);
    count_ = 0;
  }

 private:
  std::mutex mutex_;
  std::chrono::steady_clock::time_point last_{};
  std::size_t count_ = 0;
};

HttpResponse problem(int status, const std::string& code, const std::string& detail) {
  return problem_response(ApiError(status, code, detail));
}

// ---------------------------------------------------------------- connections
// Counts open connections and knows which HTTP ones are idle (waiting for a request), so that at
// the cap, or when descriptors run out, the longest-idle one makes room for a new one.
class IdleConnection {
 public:
  virtual ~IdleConnection() = default;
  // Since when it waits for a request (steady-clock ns), or -1 while it is busy.
  virtual std::int64_t idle_since_ns() const = 0;
  // Closes it if it is still idle (on its own loop); false if it is not (a request came, or
  // it is being closed already).
  virtual bool evict() = 0;
};

class Connections {
 public:
  explicit Connections(std::size_t cap) : cap_(cap) {}
  std::size_t cap() const { return cap_; }
  std::size_t open() const { return open_.load(); }

  // An open connection for as long as the returned ticket lives.
  std::shared_ptr<void> ticket() {
    ++open_;
    return {nullptr, [this](void*) { --open_; }};
  }
  void watch(const std::weak_ptr<IdleConnection>& c) {
    std::lock_guard lock(mutex_);
    http_.push_back(c);
  }
  // Closes the HTTP connection that has waited longest for a request; false if none waits.
  bool evict_longest_idle() {
    std::shared_ptr<IdleConnection> victim;
    std::int64_t since = INT64_MAX;
    std::lock_guard lock(mutex_);
    for (auto it = http_.begin(); it != http_.end();) {
      auto c = it->lock();
      if (!c) {
        it = http_.erase(it);
        continue;
      }
      const std::int64_t t = c->idle_since_ns();
      if (t >= 0 && t < since) {
        since = t;
        victim = std::move(c);
      }
      ++it;
    }
    return victim && victim->evict();
  }

 private:
  std::size_t cap_;
  std::atomic<std::size_t> open_{0};
  std::mutex mutex_;
  std::list<std::weak_ptr<IdleConnection>> http_;
};

std::int64_t steady_ns() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

// The descriptor limit less a reserve for the store, the logs and the simulation's files.
std::size_t default_connection_cap() {
  rlimit r{};
  if (getrlimit(RLIMIT_NOFILE, &r) != 0 || r.rlim_cur == RLIM_INFINITY) return 4096;
  const auto limit = std::size_t(r.rlim_cur);
  return limit > 96 ? limit - 64 : std::max<std::size_t>(8, limit / 2);
}

// ---------------------------------------------------------------- WebSocket session
class WsSession final : public WsClient, public std::enable_shared_from_this<WsSession> {
 public:
  WsSession(tcp::socket&& socket, ChannelHub& hub, const NetConfig& cfg, std::shared_ptr<void> ticket)
      : ws_(std::move(socket)),
        hub_(hub),
        cfg_(cfg),
        queue_(cfg.client_queue_frames, cfg.client_queue_bytes),
        tokens_(cfg.client_message_burst),
        ticket_(std::move(ticket)) {}

  ~WsSession() override = default;

  void start(http::request<http::string_body> req, std::string subprotocol) {
    beast::get_lowest_layer(ws_).socket().set_option(tcp::no_delay(true));  // 88 ms -> 0.26 ms round trips (notes)
    ws_.set_option(websocket::stream_base::timeout::suggested(beast::role_type::server));
    ws_.set_option(websocket::stream_base::decorator([subprotocol](websocket::response_type& res) {
      res.set(http::field::server, "aspectlab");
      res.set(http::field::sec_websocket_protocol, subprotocol);
    }));
    ws_.read_message_max(64 * 1024);
    ws_.async_accept(req, beast::bind_front_handler(&WsSession::on_accept, shared_from_this()));
  }

  void deliver(OutFrame f) override {
    net::post(ws_.get_executor(),
              [self = shared_from_this(), f = std::move(f)]() mutable { self->enqueue(std::move(f)); });
  }

 private:
  void on_accept(beast::error_code ec) {
    if (ec) return;
    last_refill_ = std::chrono::steady_clock::now();
    enqueue({wire_json(foxglove::server_info(cfg_.session_id)), nullptr, false, false, 0});
    enqueue({wire_json(foxglove::advertise(hub_.channels())), nullptr, false, false, 0});
    do_read();
  }

  void do_read() { ws_.async_read(buffer_, beast::bind_front_handler(&WsSession::on_read, shared_from_this())); }

  void on_read(beast::error_code ec, std::size_t) {
    if (ec || closing_) {
      hub_.remove(this);
      return;
    }
    if (!take_token()) {
      return close_for(websocket::close_code::policy_error,
                       "more than " + std::to_string(cfg_.client_message_burst) + " messages at once (" +
                           std::to_string(cfg_.client_messages_per_second) + " a second on average): closing",
                       "rate-limited");
    }
    if (!ws_.got_text()) {
      status(foxglove::StatusLevel::Error, "binary client messages are not supported");
    } else {
      const std::string text = beast::buffers_to_string(buffer_.data());
      try {
        const auto m = foxglove::parse_client_message(text);
        if (m.subscribe) {
          // One status for what a message got wrong, however many subscriptions it asked for.
          std::optional<std::string> first;
          std::size_t refused = 0;
          for (auto [sub, channel] : m.subscribe->subscriptions)
            if (auto err = hub_.subscribe(shared_from_this(), sub, channel)) {
              if (!first) first = *err;
              ++refused;
            }
          if (first)
            status(foxglove::StatusLevel::Error,
                   *first + (refused > 1 ? " (and " + std::to_string(refused - 1) + " more refused)" : ""));
        } else if (m.unsubscribe) {
          for (auto sub : m.unsubscribe->subscription_ids) hub_.unsubscribe(this, sub);
        } else {
          status(foxglove::StatusLevel::Warning, "op '" + m.op + "' is not supported by this server");
        }
      } catch (const std::exception& e) {
        status(foxglove::StatusLevel::Error, std::string("bad message: ") + e.what());
      }
    }
    buffer_.consume(buffer_.size());
    do_read();
  }

  void status(foxglove::StatusLevel level, const std::string& msg) {
    enqueue({wire_json(foxglove::status(level, msg)), nullptr, false, false, 0});
  }

  // A token bucket: a burst of client_message_burst, refilled at client_messages_per_second.
  bool take_token() {
    const auto now = std::chrono::steady_clock::now();
    tokens_ =
        std::min(double(cfg_.client_message_burst),
                 tokens_ + std::chrono::duration<double>(now - last_refill_).count() * cfg_.client_messages_per_second);
    last_refill_ = now;
    if (tokens_ < 1) return false;
    tokens_ -= 1;
    return true;
  }

  // Says why in a status, then closes: the status goes out first if the client still reads.
  void close_for(websocket::close_code code, const std::string& why, const std::string& id) {
    if (closing_) return;
    closing_ = true;
    hub_.remove(this);
    closing_frame_ = wire_json(foxglove::status(foxglove::StatusLevel::Error, why, id));
    close_code_ = code;
    close_warning_("closing a WebSocket client: {}", why);
    // A client that does not read never lets a write finish: its socket goes after a moment.
    close_timer_.expires_after(std::chrono::seconds(2));
    close_timer_.async_wait([self = shared_from_this()](beast::error_code ec) {
      if (ec) return;
      beast::error_code ignored;
      beast::get_lowest_layer(self->ws_).socket().close(ignored);
    });
    if (!writing_) finish_close();  // else when the write in flight ends
  }
  void finish_close() {
    writing_ = true;
    ws_.binary(false);
    ws_.async_write(net::buffer(closing_frame_), [self = shared_from_this()](beast::error_code ec, std::size_t) {
      if (ec) return;
      self->ws_.async_close(self->close_code_, [self](beast::error_code) { self->close_timer_.cancel(); });
    });
  }
  static inline RateLimitedWarning close_warning_;

  // Runs on the session's strand.
  void enqueue(OutFrame f) {
    if (closing_) return;
    const std::size_t dropped = queue_.push(std::move(f), writing_);
    if (dropped && writing_ &&
        std::chrono::steady_clock::now() - write_started_ > std::chrono::milliseconds(cfg_.slow_client_timeout_ms)) {
      return close_for(websocket::close_code::policy_error,
                       "this connection has not taken a message for " +
                           std::to_string(cfg_.slow_client_timeout_ms / 1000) +
                           " s while its queue overflowed: closing",
                       "slow-client");
    }
    dropped_ += dropped;
    if (!writing_) do_write();
  }

  // The next frame out: a notice of what was dropped since the last one (at most one a second,
  // and never itself dropped: it goes ahead of the queue), else the queue's front.
  void do_write() {
    const auto now = std::chrono::steady_clock::now();
    if (dropped_ > reported_ && now - last_drop_notice_ > std::chrono::seconds(1)) {
      last_drop_notice_ = now;
      reported_ = dropped_;
      notice_ =
          wire_json(foxglove::status(foxglove::StatusLevel::Warning,
                                     "slow connection: dropped " + std::to_string(dropped_) +
                                         " messages so far (its queue overflowed; stale /belief and /atg went first)",
                                     "dropped-messages"));
    }
    if (notice_.empty() && queue_.empty()) {
      writing_ = false;
      return;
    }
    writing_ = true;
    write_started_ = now;
    if (!notice_.empty()) {
      ws_.binary(false);
      ws_.async_write(net::buffer(notice_), beast::bind_front_handler(&WsSession::on_write, shared_from_this()));
      return;
    }
    const OutFrame& f = queue_.front();
    ws_.binary(f.binary);
    const std::array<net::const_buffer, 2> parts = {net::buffer(f.data),
                                                    f.payload ? net::buffer(*f.payload) : net::const_buffer()};
    ws_.async_write(parts, beast::bind_front_handler(&WsSession::on_write, shared_from_this()));
  }

  void on_write(beast::error_code ec, std::size_t) {
    if (ec) {
      hub_.remove(this);
      return;
    }
    writing_ = false;
    if (closing_) return finish_close();
    if (!notice_.empty())
      notice_.clear();
    else
      queue_.pop_front();
    do_write();
  }

  websocket::stream<beast::tcp_stream> ws_;
  beast::flat_buffer buffer_;
  ChannelHub& hub_;
  const NetConfig& cfg_;  // its session_id is the server run's: a client that reconnects keeps its data
  SendQueue queue_;
  bool writing_ = false;
  std::chrono::steady_clock::time_point write_started_{};
  std::size_t dropped_ = 0, reported_ = 0;  // frames dropped, and how many of them the client was told of
  std::string notice_;                      // a drop notice being written
  std::chrono::steady_clock::time_point last_drop_notice_{};
  double tokens_;
  std::chrono::steady_clock::time_point last_refill_{};
  bool closing_ = false;
  std::string closing_frame_;
  websocket::close_code close_code_ = websocket::close_code::normal;
  net::steady_timer close_timer_{ws_.get_executor()};
  std::shared_ptr<void> ticket_;  // counts this connection as open
};

// ---------------------------------------------------------------- HTTP session
class HttpSession : public IdleConnection, public std::enable_shared_from_this<HttpSession> {
 public:
  HttpSession(tcp::socket&& socket, const Api& api, ChannelHub& hub, const NetConfig& cfg, const SitePolicy& policy,
              const AccessGate& gate, net::io_context& handlers, Connections& connections)
      : stream_(std::move(socket)),
        api_(api),
        hub_(hub),
        cfg_(cfg),
        policy_(policy),
        gate_(gate),
        handlers_(handlers),
        connections_(connections),
        ticket_(connections.ticket()) {}

  void run() {
    net::dispatch(stream_.get_executor(), beast::bind_front_handler(&HttpSession::do_read, shared_from_this()));
  }

  std::int64_t idle_since_ns() const override { return idle_since_ns_.load(); }
  bool evict() override {
    std::int64_t since = idle_since_ns_.load();
    if (since < 0 || !idle_since_ns_.compare_exchange_strong(since, -1)) return false;  // chosen once only
    net::post(stream_.get_executor(), [self = shared_from_this()] {
      self->evicted_ = true;
      beast::error_code ec;
      self->stream_.socket().shutdown(tcp::socket::shutdown_both, ec);
      self->stream_.socket().close(ec);
    });
    return true;
  }

 private:
  void do_read() {
    parser_.emplace();
    parser_->body_limit(cfg_.body_limit);
    parser_->header_limit(16 * 1024);
    stream_.expires_after(std::chrono::seconds(30));
    head_ = false;
    idle_since_ns_ = steady_ns();
    http::async_read(stream_, buffer_, *parser_, beast::bind_front_handler(&HttpSession::on_read, shared_from_this()));
  }

  void on_read(beast::error_code ec, std::size_t) {
    idle_since_ns_ = -1;
    if (evicted_ || ec == net::error::operation_aborted) return;
    if (ec == http::error::end_of_stream || ec == beast::error::timeout || ec == net::error::connection_reset) {
      return close();
    }
    if (ec == http::error::body_limit) {
      return send(
          problem(413, "payload_too_large", "the request body exceeds " + std::to_string(cfg_.body_limit) + " bytes"),
          11, false);
    }
    if (ec == http::error::header_limit) {
      return send(problem(431, "bad_request", "the request headers are too large"), 11, false);
    }
    if (ec) { return send(problem(400, "bad_request", "malformed HTTP request: " + ec.message()), 11, false); }
    auto req = parser_->release();
    head_ = req.method() == http::verb::head;
    RequestHead head{std::string(req.method_string()),
                     req.version(),
                     std::string(req[http::field::host]),
                     std::string(req[http::field::origin]),
                     std::string(req[http::field::content_type]),
                     !req.body().empty(),
                     websocket::is_upgrade(req),
                     std::string(req.target()),
                     std::string(req[http::field::authorization]),
                     std::string(req[http::field::cookie])};
    if (auto refused = policy_.refusal(head)) return send(*refused, req.version(), false);
    if (auto answer = gate_.answer(head)) return send(*answer, req.version(), req.keep_alive());

    if (websocket::is_upgrade(req)) {
      if (req.target() != "/ws")
        return send(problem(404, "not_found", "WebSocket is served at /ws"), req.version(), false);
      auto proto = foxglove::choose_subprotocol(std::string(req[http::field::sec_websocket_protocol]));
      if (!proto)
        return send(problem(400, "bad_request",
                            "offer subprotocol foxglove.websocket.v1 or foxglove.sdk.v1 in Sec-WebSocket-Protocol"),
                    req.version(), false);
      stream_.expires_never();
      std::make_shared<WsSession>(stream_.release_socket(), hub_, cfg_, connections_.ticket())
          ->start(std::move(req), *proto);
      return;
    }

    HttpRequest r;
    r.method = std::string(req.method_string());
    r.target = std::string(req.target());
    for (const auto& f : req) {
      std::string name(f.name_string());
      for (char& c : name) c = char(std::tolower(static_cast<unsigned char>(c)));
      r.headers[name] = std::string(f.value());
    }
    r.body = std::move(req.body());
    const unsigned version = req.version();
    const bool keep_alive = req.keep_alive();
    // REST reads the store and builds JSON: on the handler pool, so /healthz and the files
    // (answered here, from memory) never wait behind it.
    if (r.target.rfind("/api/v1/", 0) == 0) {
      net::post(handlers_, [self = shared_from_this(), r = std::move(r), version, keep_alive]() mutable {
        HttpResponse resp = self->api_.handle(r);
        net::post(self->stream_.get_executor(), [self, resp = std::move(resp), version, keep_alive]() mutable {
          self->send(std::move(resp), version, keep_alive);
        });
      });
      return;
    }
    send(api_.handle(r), version, keep_alive);
  }

  void send(HttpResponse r, unsigned version, bool keep_alive) {
    auto out = std::make_shared<Outgoing>(std::move(r), version, keep_alive, head_);
    http::async_write(stream_, out->res,
                      [self = shared_from_this(), out, keep_alive](beast::error_code ec, std::size_t) {
                        if (ec || !keep_alive) return self->close();
                        self->do_read();
                      });
  }

  // Half-close, then read and discard what the client still sends (e.g. the rest of an
  // oversized body) for a moment: closing with unread input would reset the connection and
  // could destroy the response before the client reads it.
  void close() {
    beast::error_code ec;
    stream_.socket().shutdown(tcp::socket::shutdown_send, ec);
    stream_.expires_after(std::chrono::seconds(2));
    drain();
  }
  void drain() {
    drain_buffer_.resize(16 * 1024);
    stream_.async_read_some(net::buffer(drain_buffer_),
                            [self = shared_from_this()](beast::error_code ec, std::size_t n) {
                              self->drained_ += n;
                              if (!ec && self->drained_ < 16 * 1024 * 1024) self->drain();
                            });
  }
  std::vector<char> drain_buffer_;
  std::size_t drained_ = 0;

  beast::tcp_stream stream_;
  beast::flat_buffer buffer_;
  std::optional<http::request_parser<http::string_body>> parser_;
  const Api& api_;
  ChannelHub& hub_;
  const NetConfig& cfg_;
  const SitePolicy& policy_;
  const AccessGate& gate_;
  net::io_context& handlers_;  // the REST handler threads' loop
  Connections& connections_;
  std::shared_ptr<void> ticket_;  // counts this connection as open
  std::atomic<std::int64_t> idle_since_ns_{-1};
  bool evicted_ = false;
  bool head_ = false;  // the request being answered is a HEAD
};

}  // namespace

struct NetServer::Impl {
  NetConfig cfg;
  const Api& api;
  ChannelHub& hub;
  // One event loop per network thread, each connection on one of them: its handlers never
  // hop threads and need no strand.
  std::vector<std::unique_ptr<net::io_context>> loops;
  std::size_t next_loop = 0;
  net::io_context& ioc;  // the first loop: accepting, signals
  tcp::acceptor acceptor{ioc};
  net::signal_set signals{ioc, SIGINT, SIGTERM};
  net::steady_timer accept_backoff{ioc};
  net::io_context handlers;  // run by the handler threads
  Connections connections;
  SitePolicy policy;
  AccessGate gate;
  RateLimitedWarning pressure_warning;

  Impl(const NetConfig& c, const Api& a, ChannelHub& h)
      : cfg(c),
        api(a),
        hub(h),
        loops(make_loops(c.threads)),
        ioc(*loops.front()),
        handlers(handler_thread_count(c)),
        connections(c.max_connections ? c.max_connections : default_connection_cap()),
        policy(SitePolicy::for_bind(c.host, c.allowed_hosts)),
        gate(c.token) {
    if (cfg.session_id.empty()) cfg.session_id = new_session_id();
  }

  static int handler_thread_count(const NetConfig& c) {
    return c.handler_threads > 0 ? c.handler_threads : int(std::max(2u, std::thread::hardware_concurrency()));
  }

  static std::vector<std::unique_ptr<net::io_context>> make_loops(int n) {
    std::vector<std::unique_ptr<net::io_context>> v;
    for (int i = 0; i < std::max(1, n); ++i) v.push_back(std::make_unique<net::io_context>(1));
    return v;
  }

  // One per server run (Foxglove's sessionId): when it started and a random part.
  static std::string new_session_id() {
    const auto ms =
        std::chrono::duration_cast<std::chrono::milliseconds>(std::chrono::system_clock::now().time_since_epoch())
            .count();
    std::random_device rd;
    char buf[64];
    std::snprintf(buf, sizeof buf, "aspectlab-%llx-%08x", static_cast<unsigned long long>(ms), unsigned(rd()));
    return buf;
  }

  void do_accept() {
    net::io_context& loop = *loops[next_loop++ % loops.size()];
    acceptor.async_accept(loop, [this](beast::error_code ec, tcp::socket socket) {
      if (!acceptor.is_open()) return;
      if (ec == net::error::no_descriptors || ec == net::error::no_buffer_space || ec == net::error::no_memory ||
          ec == beast::errc::too_many_files_open_in_system) {
        // Out of descriptors: make room, and wait a moment rather than spin on accept.
        const bool made_room = connections.evict_longest_idle();
        pressure_warning("accept failed ({}) with {} connections open: {}; accepting again in 50 ms", ec.message(),
                         connections.open(), made_room ? "closed the longest-idle one" : "none is idle to close");
        accept_backoff.expires_after(std::chrono::milliseconds(50));
        accept_backoff.async_wait([this](beast::error_code e) {
          if (!e) do_accept();
        });
        return;
      }
      if (!ec) {
        if (connections.open() >= connections.cap() && !connections.evict_longest_idle()) {
          pressure_warning("{} connections open, the cap, and none idle: refused a new one", connections.open());
          beast::error_code ignored;
          socket.close(ignored);
        } else {
          if (connections.open() >= connections.cap())
            pressure_warning("{} connections open, the cap: closed the longest-idle one", connections.open());
          auto session =
              std::make_shared<HttpSession>(std::move(socket), api, hub, cfg, policy, gate, handlers, connections);
          connections.watch(session);
          session->run();
        }
      }
      do_accept();
    });
  }
};

NetServer::NetServer(const NetConfig& config, const Api& api, ChannelHub& hub)
    : impl_(std::make_unique<Impl>(config, api, hub)) {
  auto& a = impl_->acceptor;
  const tcp::endpoint ep{net::ip::make_address(config.host), config.port};
  a.open(ep.protocol());
  a.set_option(net::socket_base::reuse_address(true));
  a.bind(ep);
  a.listen(net::socket_base::max_listen_connections);
}

NetServer::~NetServer() = default;

std::uint16_t NetServer::port() const { return impl_->acceptor.local_endpoint().port(); }

std::string NetServer::issue_login_code() const {
  return impl_->gate.open() ? std::string() : impl_->gate.issue_login_code();
}

void NetServer::run(const std::function<void(std::uint16_t)>& ready) {
  impl_->signals.async_wait([this](beast::error_code, int) { stop(); });
  impl_->do_accept();
  spdlog::info("at most {} connections open at once", impl_->connections.cap());
  if (ready) ready(port());
  std::vector<std::thread> threads;
  std::vector<net::executor_work_guard<net::io_context::executor_type>> keep;  // loops idle until stop()
  for (std::size_t i = 1; i < impl_->loops.size(); ++i) {
    keep.push_back(net::make_work_guard(*impl_->loops[i]));
    threads.emplace_back([this, i] { impl_->loops[i]->run(); });
  }
  keep.push_back(net::make_work_guard(impl_->handlers));
  for (int i = 0; i < Impl::handler_thread_count(impl_->cfg); ++i)
    threads.emplace_back([this] {
      // Below the network threads: under load the store and JSON wait, not /healthz, the files
      // or the WebSocket (Linux gives each thread its own nice value).
      setpriority(PRIO_PROCESS, pid_t(syscall(SYS_gettid)), 5);
      impl_->handlers.run();
    });
  impl_->ioc.run();
  keep.clear();
  for (auto& l : impl_->loops) l->stop();
  impl_->handlers.stop();
  for (auto& t : threads) t.join();
}

void NetServer::stop() {
  net::post(impl_->ioc, [this] {
    beast::error_code ec;
    impl_->acceptor.close(ec);
    impl_->signals.cancel(ec);
    impl_->accept_backoff.cancel();
    impl_->ioc.stop();
  });
}

}  // namespace aspectlab::server
