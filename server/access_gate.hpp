// Who may use a server that others can reach (docs/architecture.md, "Security"): with a token,
// every request but /healthz carries it, as `Authorization: Bearer TOKEN` (scripts) or as the
// cookie a one-time login link sets (the dashboard: a browser sends it with every request and
// WebSocket upgrade to the server's own origin). Without a token the gate is open, which the
// server allows only on the loopback.
#pragma once
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "server/http_types.hpp"
#include "server/site_policy.hpp"

namespace aspectlab::server {

class AccessGate {
 public:
  AccessGate() = default;  // open
  explicit AccessGate(std::string token) : token_(std::move(token)) {}
  static std::string random_secret();  // 128 bits, hex

  bool open() const { return token_.empty(); }
  // A code for one GET /login?code=CODE, which sets the cookie and leads to the dashboard.
  std::string issue_login_code() const;
  // Its own answer (401; the login's redirect), or nullopt to let the request through.
  std::optional<HttpResponse> answer(const RequestHead& r) const;

 private:
  bool spend_login_code(const std::string& code) const;
  std::string token_;
  mutable std::mutex mutex_;
  mutable std::vector<std::string> login_codes_;  // issued, not yet used
};

}  // namespace aspectlab::server
