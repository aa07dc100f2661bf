#include "server/access_gate.hpp"

#include <algorithm>
#include <random>

#include "server/problem.hpp"

namespace aspectlab::server {

namespace {

constexpr const char* kCookie = "aspectlab_token";

// Compares without stopping at the first difference, so timing tells nothing of the secret.
bool same_secret(const std::string& a, const std::string& b) {
  if (a.size() != b.size()) return false;
  unsigned char diff = 0;
  for (std::size_t i = 0; i < a.size(); ++i) diff |= static_cast<unsigned char>(a[i] ^ b[i]);
  return diff == 0;
}

std::string cookie_value(const std::string& header, const std::string& name) {
  for (std::size_t start = 0; start < header.size();) {
    const std::size_t end = std::min(header.find(';', start), header.size());
    std::string pair = header.substr(start, end - start);
    pair.erase(0, pair.find_first_not_of(' '));
    if (pair.rfind(name + "=", 0) == 0) return pair.substr(name.size() + 1);
    start = end + 1;
  }
  return {};
}

}  // namespace

std::string AccessGate::random_secret() {
  std::random_device rd;  // /dev/urandom on Linux
  static const char* hex = "0123456789abcdef";
  std::string s;
  for (int i = 0; i < 8; ++i) {
    const unsigned v = rd();
    for (int k = 0; k < 4; ++k) s += hex[(v >> (4 * k)) & 0xf];
  }
  return s;
}

std::string AccessGate::issue_login_code() const {
  std::string code = random_secret();
  std::lock_guard lock(mutex_);
  login_codes_.push_back(code);
  return code;
}

bool AccessGate::spend_login_code(const std::string& code) const {
  std::lock_guard lock(mutex_);
  const auto it = std::find_if(login_codes_.begin(), login_codes_.end(),
                               [&](const std::string& c) { return same_secret(c, code); });
  if (it == login_codes_.end()) return false;
  login_codes_.erase(it);
  return true;
}

std::optional<HttpResponse> AccessGate::answer(const RequestHead& r) const {
  if (open()) return std::nullopt;
  ParsedTarget target;
  try {
    target = parse_target(r.target);
  } catch (const std::invalid_argument&) {
    target.path = r.target.substr(0, r.target.find('?'));  // a bad escape: no code to read
  }
  if (target.path == "/healthz") return std::nullopt;  // liveness probes carry no secrets
  if (target.path == "/login") {
    std::string code;
    for (const auto& [k, v] : target.query)
      if (k == "code") code = v;
    if (!spend_login_code(code))
      return problem_response(ApiError(401, "unauthorized", "this login link was used already or never issued"));
    HttpResponse res;
    res.status = 303;
    res.headers.emplace_back("Location", "/");
    res.headers.emplace_back("Set-Cookie", std::string(kCookie) + "=" + token_ + "; HttpOnly; SameSite=Strict; Path=/");
    res.headers.emplace_back("Cache-Control", "no-store");
    return res;
  }
  const std::string bearer = r.authorization.rfind("Bearer ", 0) == 0 ? r.authorization.substr(7) : std::string();
  if (same_secret(bearer, token_) || same_secret(cookie_value(r.cookie, kCookie), token_)) return std::nullopt;
  HttpResponse res = problem_response(ApiError(
      401, "unauthorized", "send the server's token as 'Authorization: Bearer TOKEN', or open its login link"));
  res.headers.emplace_back("WWW-Authenticate", "Bearer realm=\"aspectlab\"");
  return res;
}

}  // namespace aspectlab::server
