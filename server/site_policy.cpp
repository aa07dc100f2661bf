#include "server/site_policy.hpp"

#include <algorithm>
#include <cctype>

#include "server/problem.hpp"

namespace aspectlab::server {

std::string host_name(const std::string& authority) {
  std::string h = authority;
  for (char& c : h) c = char(std::tolower(static_cast<unsigned char>(c)));
  if (!h.empty() && h.front() == '[') {
    const auto close = h.find(']');
    return close == std::string::npos ? std::string{} : h.substr(1, close - 1);
  }
  const auto colon = h.find(':');
  return colon == std::string::npos ? h : h.substr(0, colon);
}

SitePolicy SitePolicy::for_bind(const std::string& bind_host, const std::vector<std::string>& extra) {
  SitePolicy p;
  p.hosts_ = {"127.0.0.1", "localhost", "::1"};
  const std::string bound = host_name(bind_host.find(':') != std::string::npos && bind_host.front() != '['
                                          ? "[" + bind_host + "]"  // a bare IPv6 literal
                                          : bind_host);
  const auto add = [&](const std::string& name) {
    if (!name.empty() && !p.allowed(name)) p.hosts_.push_back(name);
  };
  if (bound != "0.0.0.0" && bound != "::") add(bound);
  for (const std::string& e : extra) add(host_name(e));
  return p;
}

bool SitePolicy::allowed(const std::string& name) const {
  return std::find(hosts_.begin(), hosts_.end(), name) != hosts_.end();
}

std::optional<HttpResponse> SitePolicy::refusal(const RequestHead& r) const {
  const auto refuse = [](int status, const char* code, const std::string& detail) {
    return std::optional<HttpResponse>(problem_response(ApiError(status, code, detail)));
  };
  if (r.host.empty()) {
    if (r.version >= 11) return refuse(400, "missing_host", "an HTTP/1.1 request must send a Host header");
  } else if (!allowed(host_name(r.host))) {
    return refuse(421, "misdirected_request", "this server does not answer to the host '" + r.host + "'");
  }
  const bool mutating = r.method != "GET" && r.method != "HEAD" && r.method != "OPTIONS";
  if (!r.origin.empty() && (r.websocket || mutating)) {
    const auto scheme = r.origin.find("://");
    const bool ours = r.origin != "null" && scheme != std::string::npos &&
                      (r.origin.compare(0, scheme, "http") == 0 || r.origin.compare(0, scheme, "https") == 0) &&
                      allowed(host_name(r.origin.substr(scheme + 3)));
    if (!ours) return refuse(403, "origin_not_allowed", "requests from the page at '" + r.origin + "' are refused");
  }
  if (mutating && !r.websocket) {
    const std::string& ct = r.content_type;
    const bool json = is_json_media_type(ct);
    if ((!ct.empty() && !json) || (ct.empty() && r.has_body))
      return refuse(
          415, "unsupported_media_type",
          "a " + r.method + " carries application/json or no body, got '" + (ct.empty() ? "(none)" : ct) + "'");
  }
  return std::nullopt;
}

}  // namespace aspectlab::server
