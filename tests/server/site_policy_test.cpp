// Other sites cannot drive the lab: the policy on its own, then against a real server over
// loopback (a rebound host name, a foreign page's POST, cancel and WebSocket, files reached
// through a symbolic link out of the web root, a NUL in a path).
#include "server/site_policy.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "test_client.hpp"

namespace aspectlab::server {
namespace {

RequestHead head(std::string method, std::string host, std::string origin = "", std::string content_type = "",
                 bool has_body = false, bool websocket = false) {
  return {std::move(method), 11, std::move(host), std::move(origin), std::move(content_type), has_body, websocket};
}

std::string code_of(const std::optional<HttpResponse>& r) {
  return r ? nlohmann::json::parse(r->body)["code"].get<std::string>() : "";
}

TEST(SitePolicy, TheHostMustNameTheServer) {
  const SitePolicy p = SitePolicy::for_bind("127.0.0.1");
  EXPECT_FALSE(p.refusal(head("GET", "127.0.0.1:8080")));
  EXPECT_FALSE(p.refusal(head("GET", "LocalHost")));
  EXPECT_FALSE(p.refusal(head("GET", "[::1]:8080")));
  EXPECT_EQ(code_of(p.refusal(head("GET", "attacker.example"))), "misdirected_request");
  EXPECT_EQ(p.refusal(head("GET", "attacker.example:8080"))->status, 421);
  EXPECT_EQ(code_of(p.refusal(head("GET", ""))), "missing_host");  // HTTP/1.1 requires it
  RequestHead old = head("GET", "");
  old.version = 10;
  EXPECT_FALSE(p.refusal(old));
}

TEST(SitePolicy, AServerBoundElsewhereAnswersToThatAddressAndToNamesItIsGiven) {
  EXPECT_FALSE(SitePolicy::for_bind("192.168.1.5").refusal(head("GET", "192.168.1.5:8080")));
  EXPECT_TRUE(SitePolicy::for_bind("0.0.0.0").refusal(head("GET", "0.0.0.0")));  // a wildcard is no name
  const SitePolicy named = SitePolicy::for_bind("0.0.0.0", {"lab.example"});
  EXPECT_FALSE(named.refusal(head("POST", "lab.example", "http://lab.example:8080")));
}

TEST(SitePolicy, ABrowsersOriginMustBeTheServersForWebSocketsAndChanges) {
  const SitePolicy p = SitePolicy::for_bind("127.0.0.1");
  EXPECT_EQ(code_of(p.refusal(head("POST", "127.0.0.1", "http://evil.example", "application/json", true))),
            "origin_not_allowed");
  EXPECT_EQ(code_of(p.refusal(head("GET", "127.0.0.1", "http://evil.example", "", false, true))), "origin_not_allowed");
  EXPECT_EQ(code_of(p.refusal(head("POST", "127.0.0.1", "null", "application/json", true))), "origin_not_allowed");
  EXPECT_FALSE(p.refusal(head("GET", "127.0.0.1", "http://127.0.0.1:8080", "", false, true)));
  EXPECT_FALSE(p.refusal(head("POST", "localhost", "http://localhost:5173", "application/json", true)));
  // A page may embed a read (the browser keeps its answer from that page): no Origin check on GET.
  EXPECT_FALSE(p.refusal(head("GET", "127.0.0.1", "http://evil.example")));
}

TEST(SitePolicy, AChangeCarriesJsonOrNothing) {
  const SitePolicy p = SitePolicy::for_bind("127.0.0.1");
  EXPECT_EQ(code_of(p.refusal(head("POST", "127.0.0.1", "", "text/plain", true))), "unsupported_media_type");
  EXPECT_EQ(code_of(p.refusal(head("POST", "127.0.0.1", "", "application/x-www-form-urlencoded", false))),
            "unsupported_media_type");
  EXPECT_EQ(code_of(p.refusal(head("POST", "127.0.0.1", "", "", true))), "unsupported_media_type");
  EXPECT_FALSE(p.refusal(head("POST", "127.0.0.1")));  // curl -X POST .../tasks/1:cancel
  EXPECT_FALSE(p.refusal(head("POST", "127.0.0.1", "", "application/json; charset=utf-8", true)));
  EXPECT_FALSE(p.refusal(head("POST", "127.0.0.1", "", "Application/JSON", true)));  // media types ignore case
  EXPECT_EQ(code_of(p.refusal(head("POST", "127.0.0.1", "", "application/jsonp", true))), "unsupported_media_type");
}

}  // namespace
}  // namespace aspectlab::server

namespace aspectlab::testing {
namespace {

class SiteOverLoopback : public SharedServerTest<SiteOverLoopback> {};

int status_of(const std::string& answer) {
  return answer.rfind("HTTP/1.1 ", 0) == 0 ? std::stoi(answer.substr(9, 3)) : 0;
}

std::string get(const std::string& target, const std::string& host = "127.0.0.1") {
  return "GET " + target + " HTTP/1.1\r\nHost: " + host + "\r\nConnection: close\r\n\r\n";
}

TEST_F(SiteOverLoopback, ARequestForAnotherHostIsRefused) {
  EXPECT_EQ(status_of(raw_http(port(), get("/healthz"))), 200);
  const std::string rebound = raw_http(port(), get("/healthz", "attacker.example"));
  EXPECT_EQ(status_of(rebound), 421) << rebound;
  EXPECT_NE(rebound.find("misdirected_request"), std::string::npos);
  EXPECT_EQ(status_of(raw_http(port(), "GET /healthz HTTP/1.1\r\nConnection: close\r\n\r\n")), 400);
}

TEST_F(SiteOverLoopback, AForeignPageCannotStartCancelOrSubscribe) {
  const auto tasks = [&] { return http(port(), "GET", "/api/v1/tasks").json()["tasks"].size(); };
  const std::size_t before = tasks();
  const std::string body = R"({"kind":"recognize","scenario":"two-boxes","seed":1})";
  const std::string post =
      "POST /api/v1/tasks HTTP/1.1\r\nHost: 127.0.0.1\r\nOrigin: http://evil.example\r\n"
      "Content-Type: application/json\r\nContent-Length: " +
      std::to_string(body.size()) + "\r\nConnection: close\r\n\r\n" + body;
  EXPECT_EQ(status_of(raw_http(port(), post)), 403);
  EXPECT_EQ(tasks(), before);  // nothing was queued
  const std::string id = std::to_string(start(nlohmann::json::parse(body))["id"].get<int>());
  const std::string cancel = "POST /api/v1/tasks/" + id +
                             ":cancel HTTP/1.1\r\nHost: 127.0.0.1\r\nOrigin: http://evil.example\r\n"
                             "Content-Type: text/plain\r\nContent-Length: 1\r\nConnection: close\r\n\r\nx";
  EXPECT_EQ(status_of(raw_http(port(), cancel)), 403);
  const std::string no_origin = "POST /api/v1/tasks/" + id +
                                ":cancel HTTP/1.1\r\nHost: 127.0.0.1\r\nContent-Type: text/plain\r\n"
                                "Content-Length: 1\r\nConnection: close\r\n\r\nx";
  EXPECT_EQ(status_of(raw_http(port(), no_origin)), 415);
  EXPECT_NE(wait_task(port(), std::stoll(id))["status"], "CANCELLED");
  const std::string upgrade =
      "GET /ws HTTP/1.1\r\nHost: 127.0.0.1\r\nUpgrade: websocket\r\nConnection: Upgrade\r\n"
      "Sec-WebSocket-Key: dGhlIHNhbXBsZSBub25jZQ==\r\nSec-WebSocket-Version: 13\r\n"
      "Sec-WebSocket-Protocol: foxglove.websocket.v1\r\nOrigin: http://evil.example\r\n\r\n";
  const std::string ws = raw_http(port(), upgrade);
  EXPECT_EQ(status_of(ws), 403) << ws;
}

TEST_F(SiteOverLoopback, OnlyRealFilesInsideTheWebRootAreServed) {
  namespace fs = std::filesystem;
  const fs::path web = server_->dir() / "web";
  std::ofstream(server_->dir() / "outside.txt") << "secret";
  fs::create_symlink(server_->dir() / "outside.txt", web / "leak.txt");
  fs::create_directory_symlink("/etc", web / "etc");
  fs::create_symlink(web / "index.html", web / "alias.html");  // a link that stays inside
  EXPECT_EQ(status_of(raw_http(port(), get("/leak.txt"))), 404);
  EXPECT_EQ(status_of(raw_http(port(), get("/etc/hostname"))), 404);
  EXPECT_EQ(status_of(raw_http(port(), get("/alias.html"))), 200);
  const std::string nul = raw_http(port(), get("/index.html%00.js"));
  EXPECT_EQ(status_of(nul), 400) << nul;
  EXPECT_EQ(status_of(raw_http(port(), get("/"))), 200);
}

// A file comes gzipped to a client that takes it, with an ETag that a revalidation answers with
// 304 and no body.
TEST_F(SiteOverLoopback, FilesComeGzippedWhenAskedAndRevalidateWith304) {
  std::string css;
  for (int i = 0; i < 200; ++i) css += ".c" + std::to_string(i) + " { color: red; }\n";
  std::ofstream(server_->dir() / "web" / "assets" / "app-2.css") << css;
  const HttpResult plain = http(port(), "GET", "/assets/app-2.css");
  ASSERT_EQ(plain.status, 200);
  EXPECT_EQ(plain.body, css);
  EXPECT_EQ(plain.header("content-encoding"), "");
  EXPECT_EQ(plain.header("vary"), "Accept-Encoding");
  const std::string etag = plain.header("etag");
  ASSERT_FALSE(etag.empty());
  const std::string zipped = raw_http(port(),
                                      "GET /assets/app-2.css HTTP/1.1\r\nHost: 127.0.0.1\r\n"
                                      "Accept-Encoding: gzip, br\r\nConnection: close\r\n\r\n");
  EXPECT_NE(zipped.find("Content-Encoding: gzip"), std::string::npos) << zipped.substr(0, 400);
  EXPECT_LT(zipped.size(), css.size() / 2);
  const std::string again =
      raw_http(port(), "GET /assets/app-2.css HTTP/1.1\r\nHost: 127.0.0.1\r\nIf-None-Match: " + etag +
                           "\r\nConnection: close\r\n\r\n");
  EXPECT_EQ(status_of(again), 304) << again;
}

}  // namespace
}  // namespace aspectlab::testing
