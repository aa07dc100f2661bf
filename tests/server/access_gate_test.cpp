// The access token: unit cases of the gate, then a real server started with --token.
#include "server/access_gate.hpp"

#include <gtest/gtest.h>

#include "test_client.hpp"

namespace aspectlab::server {
namespace {

RequestHead get(std::string target, std::string authorization = "", std::string cookie = "") {
  RequestHead h;
  h.method = "GET";
  h.host = "127.0.0.1";
  h.target = std::move(target);
  h.authorization = std::move(authorization);
  h.cookie = std::move(cookie);
  return h;
}

TEST(AccessGate, WithoutATokenEverythingPasses) {
  const AccessGate open;
  EXPECT_FALSE(open.answer(get("/api/v1/trials")));
  EXPECT_TRUE(open.issue_login_code().size() == 32);  // issued, but nothing asks for it
}

TEST(AccessGate, WithATokenOnlyItsBearerOrCookieAndHealthzPass) {
  const AccessGate gate("s3cret-token");
  EXPECT_FALSE(gate.answer(get("/api/v1/trials", "Bearer s3cret-token")));
  EXPECT_FALSE(gate.answer(get("/ws", "", "theme=dark; aspectlab_token=s3cret-token")));
  EXPECT_FALSE(gate.answer(get("/healthz")));
  for (const RequestHead& h : {get("/api/v1/trials"), get("/"), get("/api/v1/trials", "Bearer s3cret-tokeX"),
                               get("/api/v1/trials", "Basic s3cret-token"), get("/ws", "", "aspectlab_token=s3cret")}) {
    const auto r = gate.answer(h);
    ASSERT_TRUE(r) << h.target << " " << h.authorization << " " << h.cookie;
    EXPECT_EQ(r->status, 401);
    EXPECT_NE(r->body.find("\"code\":\"unauthorized\""), std::string::npos);
  }
}

TEST(AccessGate, ALoginLinkWorksOnceAndSetsTheCookie) {
  const AccessGate gate("tok");
  const std::string code = gate.issue_login_code();
  const auto first = gate.answer(get("/login?code=" + code));
  ASSERT_TRUE(first);
  EXPECT_EQ(first->status, 303);
  bool cookie = false;
  for (const auto& [k, v] : first->headers)
    if (k == "Set-Cookie") cookie = v.rfind("aspectlab_token=tok;", 0) == 0 && v.find("HttpOnly") != std::string::npos;
  EXPECT_TRUE(cookie);
  EXPECT_EQ(gate.answer(get("/login?code=" + code))->status, 401);  // spent
  EXPECT_EQ(gate.answer(get("/login?code=made-up"))->status, 401);
}

}  // namespace
}  // namespace aspectlab::server

namespace aspectlab::testing {
namespace {

std::string request(const std::string& target, const std::string& extra_headers = "") {
  return "GET " + target + " HTTP/1.1\r\nHost: 127.0.0.1\r\nConnection: close\r\n" + extra_headers + "\r\n";
}

// A server with a token refuses what does not carry it; the printed login link lets a browser
// in once, with a cookie that then opens the API and the WebSocket.
TEST(AccessToken, AServerWithATokenAnswersOnlyThoseWhoCarryIt) {
  ServerProcess server({}, {"--token", "lab-token-123"});
  EXPECT_EQ(http(server.port(), "GET", "/healthz").status, 200);
  const HttpResult refused = http(server.port(), "GET", "/api/v1/trials");
  EXPECT_EQ(refused.status, 401);
  EXPECT_EQ(refused.header("www-authenticate"), "Bearer realm=\"aspectlab\"");
  EXPECT_EQ(http(server.port(), "GET", "/").status, 401);
  EXPECT_NE(raw_http(server.port(), request("/api/v1/trials", "Authorization: Bearer lab-token-123\r\n"))
                .find("HTTP/1.1 200"),
            std::string::npos);
  EXPECT_THROW(WsTestClient(server.port(), {"foxglove.websocket.v1"}), std::exception);  // no upgrade without it

  ASSERT_FALSE(server.login_path().empty()) << "no login link printed";
  const std::string login = raw_http(server.port(), request(server.login_path()));
  EXPECT_NE(login.find("HTTP/1.1 303"), std::string::npos) << login;
  EXPECT_NE(login.find("aspectlab_token=lab-token-123"), std::string::npos);
  EXPECT_NE(raw_http(server.port(), request(server.login_path())).find("HTTP/1.1 401"), std::string::npos);  // once
  EXPECT_NE(raw_http(server.port(), request("/api/v1/trials", "Cookie: aspectlab_token=lab-token-123\r\n"))
                .find("HTTP/1.1 200"),
            std::string::npos);
}

}  // namespace
}  // namespace aspectlab::testing
