// Seeded random requests against a real server: whatever arrives, the answer is a success or
// a problem+json with a stable code, never a 500 or a crash, and the server stays up.
#include <random>
#include <set>

#include <gtest/gtest.h>

#include "test_client.hpp"

namespace aspectlab::testing {
namespace {

using nlohmann::json;

// Random %-escaped bytes, plain characters and path pieces.
std::string random_segment(std::mt19937_64& rng) {
  static const char* pieces[] = {
      "1",      "0",      "-1",     "abc",       "99999999999999999999", "..", ":cancel", "%2e", "%00",
      "%C3%A9", "%E2%82", "%C0%AF", "%ED%A0%80", "%F4%90%80%80",         "%",  "%g1",     "+",   "~"};
  std::string s;
  const int n = 1 + int(rng() % 3);
  for (int i = 0; i < n; ++i) {
    if (rng() % 3 == 0) {
      char hex[4];
      std::snprintf(hex, sizeof hex, "%%%02X", unsigned(rng() % 256));
      s += hex;
    } else {
      s += pieces[rng() % std::size(pieces)];
    }
  }
  return s;
}

std::string random_target(std::mt19937_64& rng) {
  static const char* routes[] = {"/api/v1/tasks/",
                                 "/api/v1/trials/",
                                 "/api/v1/models/",
                                 "/api/v1/trials?planner=",
                                 "/api/v1/trials?page_size=",
                                 "/api/v1/trials?page_token=",
                                 "/api/v1/models/1/atg?object=",
                                 "/api/v1/models/1/atg?min_percent=",
                                 "/",
                                 "/assets/",
                                 "/api/v1/"};
  std::string t = routes[rng() % std::size(routes)] + random_segment(rng);
  if (rng() % 4 == 0)
    t += (t.find('?') == std::string::npos ? "?" : "&") + random_segment(rng) + "=" + random_segment(rng);
  return t;
}

json random_value(std::mt19937_64& rng) {
  switch (rng() % 12) {
    case 0:
      return nullptr;
    case 1:
      return bool(rng() % 2);
    case 2:
      return std::int64_t(rng() % 7) - 2;
    case 3:
      return std::numeric_limits<std::int64_t>::max();
    case 4:
      return 1e308;
    case 5:
      return 0.5;
    case 6:
      return "";
    case 7:
      return std::string(3000, 'a');
    case 8:
      return json::array({1, "x"});
    case 9:
      return json::object({{"a", 1}});
    default: {
      static const char* names[] = {"two-boxes", "mallet", "pomdp", "mi",          "random",      "sim", "model",
                                    "particles", "box1",   "tag4",  "mallet-lift", "searchtrack", "1",   "\u00e9"};
      return names[rng() % std::size(names)];
    }
  }
}

// A valid task request with one to three fields replaced, dropped or added.
std::string random_task(std::mt19937_64& rng) {
  static const char* fields[] = {"kind",        "scenario", "planner", "object", "seed",  "world",      "step_delay_ms",
                                 "max_actions", "belief",   "name",    "trials", "model", "frame_rate", "extra"};
  json body = rng() % 2
                  ? json{{"kind", "recognize"}, {"scenario", "two-boxes"}, {"planner", "mi"}, {"step_delay_ms", 0}}
                  : json{{"kind", "experiment"}, {"name", "searchtrack"}, {"trials", 1}};
  const int edits = 1 + int(rng() % 3);
  for (int e = 0; e < edits; ++e) {
    const std::string field = fields[rng() % std::size(fields)];
    if (rng() % 6 == 0)
      body.erase(field);
    else
      body[field] = random_value(rng);
  }
  std::string text = body.dump();
  if (rng() % 10 == 0) text.resize(rng() % (text.size() + 1));  // cut short
  return text;
}

TEST(ApiFuzz, RandomRequestsGetASuccessOrAProblemAndTheServerStaysUp) {
  ServerProcess server;
  const std::set<int> expected = {200, 202, 400, 404, 405, 409, 413, 415, 422, 503};
  std::mt19937_64 rng(20261216);
  int problems = 0, accepted = 0;
  for (int i = 0; i < 600; ++i) {
    const bool post_task = rng() % 3 == 0;
    const std::string target = post_task ? "/api/v1/tasks" : random_target(rng);
    static const char* methods[] = {"GET", "GET", "POST", "DELETE", "PUT", "HEAD"};
    const std::string method = post_task ? "POST" : methods[rng() % std::size(methods)];
    const HttpResult r = http(server.port(), method, target, post_task ? random_task(rng) : "");
    SCOPED_TRACE(method + " " + target);
    ASSERT_TRUE(expected.count(r.status)) << r.status << " " << r.body.substr(0, 300);
    if (r.status >= 400 && method != "HEAD") {
      ++problems;
      ASSERT_EQ(r.header("content-type"), "application/problem+json") << r.body.substr(0, 300);
      const json p = json::parse(r.body);
      ASSERT_TRUE(p["code"].is_string() && p["detail"].is_string()) << r.body.substr(0, 300);
    }
    if (post_task && r.status == 202) {
      ++accepted;
      http(server.port(), "POST", "/api/v1/tasks/" + std::to_string(r.json()["id"].get<std::int64_t>()) + ":cancel");
    }
  }
  EXPECT_TRUE(server.alive());
  EXPECT_EQ(http(server.port(), "GET", "/healthz").status, 200);
  EXPECT_GT(problems, 300);  // the mix is mostly wrong on purpose
  EXPECT_GT(accepted, 0);    // and some of it is right
}

}  // namespace
}  // namespace aspectlab::testing
