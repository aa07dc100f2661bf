#include "server/net.hpp"

#include <atomic>
#include <chrono>
#include <cstdio>
#include <random>
#include <thread>
#include <utility>  // before Asio: Boost 1.74 awaitable.hpp uses std::exchange
#include <vector>

#include <spdlog/spdlog.h>
#include <boost/asio.hpp>
#include <boost/asio/signal_set.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <boost/beast/websocket.hpp>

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

http::response<http::string_body> to_beast(const HttpResponse& r, unsigned version, bool keep_alive) {
  http::response<http::string_body> res{static_cast<http::status>(r.status), version};
  res.set(http::field::server, "aspectlab");
  res.set(http::field::content_type, r.content_type);
  for (const auto& [k, v] : r.headers) res.set(k, v);
  res.keep_alive(keep_alive);
  res.body() = r.body;
  res.prepare_payload();
  return res;
}

HttpResponse problem(int status, const std::string& code, const std::string& detail) {
  return problem_response(ApiError(status, code, detail));
}

// ---------------------------------------------------------------- WebSocket session
class WsSession final : public WsClient, public std::enable_shared_from_this<WsSession> {
 public:
  WsSession(tcp::socket&& socket, ChannelHub& hub, const NetConfig& cfg)
      : ws_(std::move(socket)),
        hub_(hub),
        queue_(cfg.client_queue_frames, cfg.client_queue_bytes),
        session_id_(cfg.session_id) {}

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
    enqueue({wire_json(foxglove::server_info(session_id_)), false, false, 0});
    enqueue({wire_json(foxglove::advertise(hub_.channels())), false, false, 0});
    do_read();
  }

  void do_read() { ws_.async_read(buffer_, beast::bind_front_handler(&WsSession::on_read, shared_from_this())); }

  void on_read(beast::error_code ec, std::size_t) {
    if (ec) {
      hub_.remove(this);
      return;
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
    enqueue({wire_json(foxglove::status(level, msg)), false, false, 0});
  }

  // Runs on the session's strand.
  void enqueue(OutFrame f) {
    const std::size_t dropped = queue_.push(std::move(f), writing_);
    if (dropped) {
      dropped_ += dropped;
      const auto now = std::chrono::steady_clock::now();
      if (now - last_drop_notice_ > std::chrono::seconds(1)) {  // tell the client, at most once a second
        last_drop_notice_ = now;
        queue_.push({wire_json(foxglove::status(foxglove::StatusLevel::Warning,
                                                "slow connection: dropped " + std::to_string(dropped_) +
                                                    " stale messages so far (only the newest /belief is kept)",
                                                "dropped-messages")),
                     false, false, 0},
                    writing_);
      }
    }
    if (!writing_) do_write();
  }

  void do_write() {
    if (queue_.empty()) {
      writing_ = false;
      return;
    }
    writing_ = true;
    ws_.binary(queue_.front().binary);
    ws_.async_write(net::buffer(queue_.front().data),
                    beast::bind_front_handler(&WsSession::on_write, shared_from_this()));
  }

  void on_write(beast::error_code ec, std::size_t) {
    if (ec) {
      hub_.remove(this);
      return;
    }
    queue_.pop_front();
    writing_ = false;
    do_write();
  }

  websocket::stream<beast::tcp_stream> ws_;
  beast::flat_buffer buffer_;
  ChannelHub& hub_;
  SendQueue queue_;
  bool writing_ = false;
  std::size_t dropped_ = 0;
  std::chrono::steady_clock::time_point last_drop_notice_{};
  const std::string& session_id_;  // the server run's: a client that reconnects can keep its data
};

// ---------------------------------------------------------------- HTTP session
class HttpSession : public std::enable_shared_from_this<HttpSession> {
 public:
  HttpSession(tcp::socket&& socket, const Api& api, ChannelHub& hub, const NetConfig& cfg, const SitePolicy& policy)
      : stream_(std::move(socket)), api_(api), hub_(hub), cfg_(cfg), policy_(policy) {}

  void run() {
    net::dispatch(stream_.get_executor(), beast::bind_front_handler(&HttpSession::do_read, shared_from_this()));
  }

 private:
  void do_read() {
    parser_.emplace();
    parser_->body_limit(cfg_.body_limit);
    parser_->header_limit(16 * 1024);
    stream_.expires_after(std::chrono::seconds(30));
    http::async_read(stream_, buffer_, *parser_, beast::bind_front_handler(&HttpSession::on_read, shared_from_this()));
  }

  void on_read(beast::error_code ec, std::size_t) {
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
    RequestHead head{std::string(req.method_string()),
                     req.version(),
                     std::string(req[http::field::host]),
                     std::string(req[http::field::origin]),
                     std::string(req[http::field::content_type]),
                     !req.body().empty(),
                     websocket::is_upgrade(req)};
    if (auto refused = policy_.refusal(head)) return send(*refused, req.version(), false);

    if (websocket::is_upgrade(req)) {
      if (req.target() != "/ws")
        return send(problem(404, "not_found", "WebSocket is served at /ws"), req.version(), false);
      auto proto = foxglove::choose_subprotocol(std::string(req[http::field::sec_websocket_protocol]));
      if (!proto)
        return send(problem(400, "bad_request",
                            "offer subprotocol foxglove.websocket.v1 or foxglove.sdk.v1 in Sec-WebSocket-Protocol"),
                    req.version(), false);
      stream_.expires_never();
      std::make_shared<WsSession>(stream_.release_socket(), hub_, cfg_)->start(std::move(req), *proto);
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
    send(api_.handle(r), req.version(), req.keep_alive());
  }

  void send(const HttpResponse& r, unsigned version, bool keep_alive) {
    auto res = std::make_shared<http::response<http::string_body>>(to_beast(r, version, keep_alive));
    http::async_write(stream_, *res, [self = shared_from_this(), res, keep_alive](beast::error_code ec, std::size_t) {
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
};

}  // namespace

struct NetServer::Impl {
  NetConfig cfg;
  const Api& api;
  ChannelHub& hub;
  net::io_context ioc;
  tcp::acceptor acceptor{ioc};
  net::signal_set signals{ioc, SIGINT, SIGTERM};

  SitePolicy policy;

  Impl(const NetConfig& c, const Api& a, ChannelHub& h)
      : cfg(c), api(a), hub(h), ioc(std::max(1, c.threads)), policy(SitePolicy::for_bind(c.host, c.allowed_hosts)) {
    if (cfg.session_id.empty()) cfg.session_id = new_session_id();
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
    acceptor.async_accept(net::make_strand(ioc), [this](beast::error_code ec, tcp::socket socket) {
      if (!acceptor.is_open()) return;
      if (!ec) std::make_shared<HttpSession>(std::move(socket), api, hub, cfg, policy)->run();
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

void NetServer::run(const std::function<void(std::uint16_t)>& ready) {
  impl_->signals.async_wait([this](beast::error_code, int) { stop(); });
  impl_->do_accept();
  if (ready) ready(port());
  std::vector<std::thread> threads;
  for (int i = 1; i < impl_->cfg.threads; ++i) threads.emplace_back([this] { impl_->ioc.run(); });
  impl_->ioc.run();
  for (auto& t : threads) t.join();
}

void NetServer::stop() {
  net::post(impl_->ioc, [this] {
    beast::error_code ec;
    impl_->acceptor.close(ec);
    impl_->signals.cancel(ec);
    impl_->ioc.stop();
  });
}

}  // namespace aspectlab::server
