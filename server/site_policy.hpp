// Which requests may drive the lab, checked before any route or WebSocket runs: the Host header
// must name the server (a loopback name, or the address it was bound to), so a page whose DNS
// name was rebound to 127.0.0.1 is refused; a browser's Origin, sent with every WebSocket
// upgrade and every cross-site request, must name the server too; and a request that changes
// something carries JSON or nothing, never a form or text/plain a foreign page may post freely.
// Clients that send no Origin (curl, scripts) are not browsers driven by another site.
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "server/http_types.hpp"

namespace aspectlab::server {

struct RequestHead {
  std::string method;
  unsigned version = 11;  // 10 or 11
  std::string host, origin, content_type;
  bool has_body = false;
  bool websocket = false;
  std::string target, authorization, cookie;  // what the access gate reads (server/access_gate.hpp)
};

class SitePolicy {
 public:
  // The names a server bound to `bind_host` answers to: the loopback names, the bound address
  // unless it is a wildcard, and `extra`.
  static SitePolicy for_bind(const std::string& bind_host, const std::vector<std::string>& extra = {});

  // A problem+json response when the request comes from, or is addressed to, another site.
  std::optional<HttpResponse> refusal(const RequestHead& r) const;
  const std::vector<std::string>& hosts() const { return hosts_; }

 private:
  bool allowed(const std::string& host_name) const;
  std::vector<std::string> hosts_;  // lower case, without port or brackets
};

// The host name of a Host header value or an Origin's authority: lower case, port and the
// brackets of an IPv6 literal dropped ("[::1]:8080" -> "::1").
std::string host_name(const std::string& authority);

}  // namespace aspectlab::server
