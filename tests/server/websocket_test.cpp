// The Foxglove WebSocket protocol at /ws, against a real server over loopback.
#include <thread>

#include <gtest/gtest.h>

#include "server/channel_hub.hpp"
#include "test_client.hpp"

namespace aspectlab::testing {
namespace {

using nlohmann::json;

// The server handles a client's messages in order and answers an op it does not support with
// a status naming it: once that answer is back, everything sent before it has landed. This is
// how a test knows its subscriptions are in place, without sleeping.
void sync(WsTestClient& c) {
  static int n = 0;
  const std::string op = "aspectlab.test.sync." + std::to_string(++n);
  c.send_text(json({{"op", op}}).dump());
  for (;;) {
    const auto f = c.read(std::chrono::milliseconds(10000));
    ASSERT_TRUE(f) << "no answer to " << op;
    if (f->binary) continue;  // data sent before the answer (latched messages)
    const json m = json::parse(f->data);
    if (m["op"] == "status" && m["message"].get<std::string>().find(op) != std::string::npos) return;
  }
}

class WebSocket : public SharedServerTest<WebSocket> {
 protected:
  // Handshake and the two opening messages; returns topic -> channel id.
  static std::map<std::string, std::uint32_t> open(WsTestClient& c) {
    const json info = c.read_json();
    EXPECT_EQ(info["op"], "serverInfo");
    EXPECT_EQ(info["name"], "aspectlab");
    const json adv = c.read_json();
    EXPECT_EQ(adv["op"], "advertise");
    std::map<std::string, std::uint32_t> ids;
    for (const auto& ch : adv["channels"]) ids[ch["topic"]] = ch["id"];
    return ids;
  }
};

// Foxglove's sessionId names the server run: a client that reconnects to the same server keeps
// what it has; a client that sees a new one knows the server restarted.
TEST_F(WebSocket, TheSessionIdIsTheServerRunsAcrossReconnects) {
  std::set<std::string> ids;
  for (int k = 0; k < 3; ++k) {
    WsTestClient c(port(), {"foxglove.websocket.v1"});
    const json info = c.read_json();
    ASSERT_EQ(info["op"], "serverInfo");
    ids.insert(info["sessionId"].get<std::string>());
  }
  EXPECT_EQ(ids.size(), 1u);
  EXPECT_EQ(ids.begin()->rfind("aspectlab-", 0), 0u) << *ids.begin();
  ServerProcess other;  // another run, another session
  WsTestClient c(other.port(), {"foxglove.websocket.v1"});
  EXPECT_NE(c.read_json()["sessionId"].get<std::string>(), *ids.begin());
}

// The JSON Schema subset Foxglove Studio's and Lichtblick's parsers take: every property has one
// type as a string, an array says its items, an enum says its type. Returns what breaks them.
std::vector<std::string> schema_faults(const json& s, const std::string& at) {
  std::vector<std::string> out;
  if (!s.contains("type") || !s["type"].is_string()) out.push_back(at + ": no single type");
  if (s.contains("enum") && !s.contains("type")) out.push_back(at + ": an enum without its type");
  if (s.value("type", "") == "array" && !s.contains("items")) out.push_back(at + ": an array without items");
  if (s.contains("items")) {
    auto more = schema_faults(s["items"], at + "[]");
    out.insert(out.end(), more.begin(), more.end());
  }
  if (s.contains("properties"))
    for (const auto& [name, p] : s["properties"].items()) {
      auto more = schema_faults(p, at + "." + name);
      out.insert(out.end(), more.begin(), more.end());
    }
  return out;
}

// Whether a JSON value is of a JSON Schema type.
bool of_type(const json& v, const std::string& type) {
  if (type == "integer") return v.is_number_integer();
  if (type == "number") return v.is_number();
  if (type == "string") return v.is_string();
  if (type == "object") return v.is_object();
  if (type == "array") return v.is_array();
  if (type == "boolean") return v.is_boolean();
  return false;
}

// Every advertised schema follows those rules, and the messages of a task carry their required
// fields and only fields of their declared type (a null would not be: it is left out).
TEST_F(WebSocket, EveryChannelSchemaIsOneFoxgloveClientsParseAndMessagesFollowIt) {
  WsTestClient c(port(), {"foxglove.websocket.v1"});
  ASSERT_EQ(c.read_json()["op"], "serverInfo");
  const json adv = c.read_json();
  std::map<std::uint32_t, json> schema_of;
  json subs = json::array();
  for (const auto& ch : adv["channels"]) {
    const json schema = json::parse(ch["schema"].get<std::string>());
    const auto faults = schema_faults(schema, ch["topic"].get<std::string>());
    EXPECT_TRUE(faults.empty()) << faults.front();
    schema_of[ch["id"]] = schema;
    subs.push_back({{"id", ch["id"]}, {"channelId", ch["id"]}});
  }
  EXPECT_EQ(schema_of.size(), 7u);
  c.send_text(json({{"op", "subscribe"}, {"subscriptions", subs}}).dump());
  sync(c);
  const json task = start({{"kind", "recognize"}, {"scenario", "two-boxes"}, {"object", "box2"}, {"seed", 31}});
  int checked = 0;
  bool ended = false;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(20);
  while (!ended && std::chrono::steady_clock::now() < deadline) {
    auto f = c.read();
    ASSERT_TRUE(f);
    if (!f->binary) continue;
    const DataFrame d = decode_data(f->data);
    const json& schema = schema_of.at(d.subscription);  // subscription id = channel id
    for (const auto& r : schema.value("required", json::array()))
      EXPECT_TRUE(d.payload.contains(r.get<std::string>())) << r << " missing in " << d.payload.dump();
    for (const auto& [name, v] : d.payload.items())
      if (schema["properties"].contains(name)) {
        EXPECT_TRUE(of_type(v, schema["properties"][name]["type"])) << name << " in " << d.payload.dump();
      }
    ++checked;
    ended = d.payload.value("id", -1) == task["id"] && d.payload.value("status", "") == "SUCCEEDED";
  }
  EXPECT_TRUE(ended);
  EXPECT_GT(checked, 5);
}

TEST_F(WebSocket, HandshakeEchoesTheOfferedSubprotocolAndAdvertisesTheChannels) {
  WsTestClient c(port(), {"foxglove.websocket.v1"});
  EXPECT_EQ(c.subprotocol(), "foxglove.websocket.v1");
  EXPECT_EQ(c.read_json()["op"], "serverInfo");
  const json adv = c.read_json();
  std::set<std::string> topics;
  for (const auto& ch : adv["channels"]) {
    topics.insert(ch["topic"]);
    EXPECT_EQ(ch["encoding"], "json");
    EXPECT_EQ(ch["schemaEncoding"], "jsonschema");
    const json schema = json::parse(ch["schema"].get<std::string>());  // the schema is a JSON Schema string
    EXPECT_EQ(schema["type"], "object");
  }
  EXPECT_EQ(topics,
            (std::set<std::string>{"/task/status", "/belief", "/plan/trace", "/log", "/atg", "/camera", "/scene"}));

  WsTestClient sdk(port(), {"some.other.protocol", "foxglove.sdk.v1"});
  EXPECT_EQ(sdk.subprotocol(), "foxglove.sdk.v1");
}

TEST_F(WebSocket, AnUpgradeWithoutTheSubprotocolIsRefused) {
  EXPECT_ANY_THROW(WsTestClient c(port(), {}));
  EXPECT_ANY_THROW(WsTestClient c(port(), {"chat"}));
  EXPECT_EQ(http(port(), "GET", "/healthz").status, 200);
}

TEST_F(WebSocket, SubscribersReceiveEachStepOfATaskAsItHappens) {
  WsTestClient c(port(), {"foxglove.websocket.v1"});
  auto ids = open(c);
  c.send_text(json({{"op", "subscribe"},
                    {"subscriptions",
                     {{{"id", 11}, {"channelId", ids["/plan/trace"]}},
                      {{"id", 12}, {"channelId", ids["/belief"]}},
                      {{"id", 13}, {"channelId", ids["/task/status"]}}}}})
                  .dump());
  sync(c);  // the subscriptions are in place before the task starts
  const json task = start({{"kind", "recognize"}, {"scenario", "two-boxes"}, {"object", "box1"}, {"seed", 21}});

  std::vector<int> trace_steps, belief_steps;
  json result;
  std::string final_status;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(20);
  while (std::chrono::steady_clock::now() < deadline && (result.is_null() || final_status.empty())) {
    auto f = c.read();
    ASSERT_TRUE(f);
    if (!f->binary) continue;
    const DataFrame d = decode_data(f->data);
    EXPECT_GT(d.time_ns, 1'600'000'000'000'000'000ULL);  // nanoseconds since the epoch
    if (d.payload.value("task_id", -1) != task["id"] && d.payload.value("id", -1) != task["id"]) continue;
    if (d.subscription == 11) {
      if (d.payload.contains("step")) trace_steps.push_back(d.payload["step"]["index"]);
      if (d.payload.contains("result")) result = d.payload["result"];  // the closing message: no step
    } else if (d.subscription == 12) {
      belief_steps.push_back(d.payload["step"]);
      EXPECT_NEAR(d.payload["objects"]["box1"].get<double>() + d.payload["objects"]["box2"].get<double>(), 1.0, 1e-9);
    } else if (d.subscription == 13) {
      const std::string s = d.payload["status"];
      if (s == "SUCCEEDED" || s == "FAILED") final_status = s;
    }
  }
  EXPECT_EQ(final_status, "SUCCEEDED");
  ASSERT_FALSE(result.is_null());
  EXPECT_EQ(result["truth"], "box1");
  ASSERT_EQ(int(trace_steps.size()), result["actions"].get<int>() + 1);
  for (int i = 0; i < int(trace_steps.size()); ++i) EXPECT_EQ(trace_steps[std::size_t(i)], i);
  EXPECT_FALSE(belief_steps.empty());
}

TEST_F(WebSocket, ASimTaskStreamsCameraFramesAndTheSceneWhileItsSkillsRun) {
  WsTestClient c(port(), {"foxglove.websocket.v1"});
  auto ids = open(c);
  c.send_text(json({{"op", "subscribe"},
                    {"subscriptions",
                     {{{"id", 21}, {"channelId", ids["/camera"]}},
                      {{"id", 22}, {"channelId", ids["/scene"]}},
                      {{"id", 23}, {"channelId", ids["/plan/trace"]}}}}})
                  .dump());
  sync(c);
  // Flat out (no pacing), a few frames a simulated second.
  const json task = start({{"kind", "recognize"},
                           {"scenario", "two-boxes"},
                           {"world", "sim"},
                           {"object", "box2"},
                           {"seed", 4},
                           {"frame_rate", 4},
                           {"real_time_factor", 0}});
  int images = 0, scenes = 0;
  constexpr std::size_t kBox2Tags = 6;  // data/scenes/two-boxes.json
  json result;
  std::set<int> tags_seen_in_frames;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (result.is_null() && std::chrono::steady_clock::now() < deadline) {
    auto f = c.read(std::chrono::milliseconds(30000));
    ASSERT_TRUE(f);
    if (!f->binary) continue;
    const DataFrame d = decode_data(f->data);
    if (d.subscription == 21 && d.payload["task_id"] == task["id"]) {
      EXPECT_EQ(d.payload["format"], "jpeg");
      const std::string b64 = d.payload["data"];
      EXPECT_EQ(b64.substr(0, 4), "/9j/");  // base64 of a JPEG's FF D8 FF
      for (const int t : d.payload["tags_detected"]) tags_seen_in_frames.insert(t);
      ++images;
    } else if (d.subscription == 22) {
      bool has_box = false, has_camera = false;
      for (const auto& e : d.payload["entities"]) {
        if (e["id"] == "box2") {
          // The box and a thin square on its face for each of its tags, each named beside it.
          has_box = e["cubes"].size() == 1 + kBox2Tags && e["texts"].size() == kBox2Tags;
          if (!e["texts"].empty()) EXPECT_EQ(e["texts"][0]["text"].get<std::string>().rfind("tag ", 0), 0u);
        }
        if (e["id"] == "camera") {
          // The frustum: four edges from the centre and four round the image, a line list at the camera.
          ASSERT_EQ(e["lines"].size(), 1u);
          EXPECT_EQ(e["lines"][0]["type"], 2);
          EXPECT_EQ(e["lines"][0]["points"].size(), 16u);
          EXPECT_NEAR(e["lines"][0]["pose"]["position"]["z"].get<double>(), 0.55, 1e-9);  // the scene's camera
          has_camera = true;
        }
      }
      EXPECT_TRUE(has_box);
      EXPECT_TRUE(has_camera);
      ++scenes;
    } else if (d.subscription == 23 && d.payload["task_id"] == task["id"] && d.payload.contains("result")) {
      result = d.payload["result"];
    }
  }
  ASSERT_FALSE(result.is_null());
  EXPECT_EQ(result["truth"], "box2");
  EXPECT_GE(images, 2);  // the first observation's frame and at least one more
  EXPECT_GE(scenes, 1);
  EXPECT_FALSE(tags_seen_in_frames.empty());
}

TEST_F(WebSocket, APomdpTaskStreamsTheSolversBoundsWhileItSolves) {
  WsTestClient c(port(), {"foxglove.websocket.v1"});
  auto ids = open(c);
  c.send_text(json({{"op", "subscribe"}, {"subscriptions", {{{"id", 3}, {"channelId", ids["/task/status"]}}}}}).dump());
  sync(c);
  const json task = start({{"kind", "recognize"}, {"scenario", "two-boxes"}, {"planner", "pomdp"}, {"seed", 2}});
  int solver_updates = 0;
  std::string status;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (status != "SUCCEEDED" && status != "FAILED" && std::chrono::steady_clock::now() < deadline) {
    auto f = c.read(std::chrono::milliseconds(30000));
    ASSERT_TRUE(f);
    if (!f->binary) continue;
    const DataFrame d = decode_data(f->data);
    if (d.payload.value("id", -1) != task["id"].get<int>()) continue;
    status = d.payload["status"];
    if (d.payload["progress"].contains("solver")) {
      const json& sv = d.payload["progress"]["solver"];
      EXPECT_LE(sv["lower"].get<double>(), sv["upper"].get<double>());
      ++solver_updates;
    }
  }
  EXPECT_EQ(status, "SUCCEEDED");
  EXPECT_GE(solver_updates, 3);  // about 10 s of solving, reported at most every 0.5 s
}

TEST_F(WebSocket, ANewSubscriberGetsTheChannelsLastMessageAtOnce) {
  const json task = start({{"kind", "recognize"}, {"scenario", "two-boxes"}, {"seed", 5}});
  http(port(), "GET", "/api/v1/tasks/" + std::to_string(task["id"].get<int>()));
  ASSERT_EQ(wait_task(port(), task["id"])["status"], "SUCCEEDED");
  WsTestClient c(port(), {"foxglove.websocket.v1"});
  auto ids = open(c);
  c.send_text(json({{"op", "subscribe"}, {"subscriptions", {{{"id", 1}, {"channelId", ids["/task/status"]}}}}}).dump());
  auto f = c.read(std::chrono::milliseconds(2000));
  ASSERT_TRUE(f && f->binary);
  const DataFrame d = decode_data(f->data);
  EXPECT_EQ(d.subscription, 1u);
  EXPECT_EQ(d.payload["status"], "SUCCEEDED");
}

TEST_F(WebSocket, UnsubscribedChannelsSendNothingMore) {
  WsTestClient c(port(), {"foxglove.websocket.v1"});
  auto ids = open(c);
  c.send_text(json({{"op", "subscribe"}, {"subscriptions", {{{"id", 4}, {"channelId", ids["/plan/trace"]}}}}}).dump());
  c.send_text(json({{"op", "unsubscribe"}, {"subscriptionIds", {4}}}).dump());
  sync(c);
  const json task = start({{"kind", "recognize"}, {"scenario", "two-boxes"}, {"seed", 8}});
  ASSERT_EQ(wait_task(port(), task["id"])["status"], "SUCCEEDED");
  // The next frame must be the latched /log for the new subscription, not a trace frame.
  c.send_text(json({{"op", "subscribe"}, {"subscriptions", {{{"id", 5}, {"channelId", ids["/log"]}}}}}).dump());
  for (;;) {
    auto f = c.read(std::chrono::milliseconds(2000));
    ASSERT_TRUE(f);
    if (!f->binary) continue;  // a latched trace may have been sent between subscribe and unsubscribe
    const DataFrame d = decode_data(f->data);
    if (d.subscription == 4) {
      // Only the latched message sent at subscribe time may carry id 4; it predates the task.
      EXPECT_NE(d.payload.value("task_id", -1), task["id"].get<int>());
      continue;
    }
    EXPECT_EQ(d.subscription, 5u);
    break;
  }
}

TEST_F(WebSocket, BadClientMessagesGetAnErrorStatusAndTheConnectionLives) {
  WsTestClient c(port(), {"foxglove.websocket.v1"});
  auto ids = open(c);
  for (const std::string bad :
       {"not json", R"({"op": 5})", R"({"op":"subscribe","subscriptions":[{"id":-1,"channelId":1}]})",
        R"({"op":"subscribe","subscriptions":[{"id":1,"channelId":999}]})"}) {
    c.send_text(bad);
    const json s = c.read_json();
    EXPECT_EQ(s["op"], "status") << bad;
    EXPECT_EQ(s["level"], 2) << bad;
  }
  c.send_text(R"({"op":"advertise","channels":[]})");
  EXPECT_EQ(c.read_json()["level"], 1);  // not supported: a warning
  c.send_text(json({{"op", "subscribe"}, {"subscriptions", {{{"id", 2}, {"channelId", ids["/log"]}}}}}).dump());
  c.send_text(json({{"op", "subscribe"}, {"subscriptions", {{{"id", 2}, {"channelId", ids["/belief"]}}}}}).dump());
  for (;;) {  // a latched /log frame may come first
    auto f = c.read();
    ASSERT_TRUE(f);
    if (f->binary) continue;
    const json s = json::parse(f->data);
    EXPECT_EQ(s["op"], "status");
    EXPECT_NE(s["message"].get<std::string>().find("already in use"), std::string::npos);
    break;
  }
}

// One client cannot hold the hub with a flood of subscriptions: past the cap each is refused,
// one status says so for the whole message, and the connection goes on working.
TEST_F(WebSocket, ASubscriptionFloodIsCappedWithOneStatus) {
  WsTestClient c(port(), {"foxglove.websocket.v1"});
  auto ids = open(c);
  json subs = json::array();
  for (int k = 0; k < 1000; ++k) subs.push_back({{"id", 100 + k}, {"channelId", ids["/task/status"]}});
  c.send_text(json({{"op", "subscribe"}, {"subscriptions", subs}}).dump());
  int statuses = 0;
  std::string message;
  for (;;) {
    const auto f = c.read(std::chrono::milliseconds(10000));
    ASSERT_TRUE(f);
    if (f->binary) continue;
    const json s = json::parse(f->data);
    ASSERT_EQ(s["op"], "status");
    ++statuses;
    message = s["message"];
    break;
  }
  EXPECT_EQ(statuses, 1);
  EXPECT_NE(message.find(std::to_string(server::kMaxSubscriptionsPerClient) + " subscriptions"), std::string::npos)
      << message;
  EXPECT_NE(message.find("and " + std::to_string(1000 - server::kMaxSubscriptionsPerClient - 1) + " more refused"),
            std::string::npos)
      << message;
  // Unsubscribing frees room: one more subscription is taken.
  c.send_text(json({{"op", "unsubscribe"}, {"subscriptionIds", {100}}}).dump());
  c.send_text(json({{"op", "subscribe"}, {"subscriptions", {{{"id", 5000}, {"channelId", ids["/log"]}}}}}).dump());
  c.send_text(json({{"op", "aspectlab.test.after-flood"}}).dump());
  for (;;) {  // every answer up to the unsupported op's warning: no error among them
    const auto f = c.read(std::chrono::milliseconds(10000));
    ASSERT_TRUE(f);
    if (f->binary) continue;  // the latched /log message of the new subscription
    const json s = json::parse(f->data);
    ASSERT_NE(s["level"], 2) << s.dump();
    if (s["message"].get<std::string>().find("after-flood") != std::string::npos) break;
  }
}

// Two sim tasks streaming camera frames (tens of KB each) as fast as the physics runs: far more
// than the socket buffers hold, so a client that does not read falls behind.
std::set<int> start_streaming_sim_tasks(std::uint16_t port) {
  std::set<int> ids;
  for (int seed : {41, 42}) {
    const HttpResult r = http(port, "POST", "/api/v1/tasks",
                              json({{"kind", "recognize"},
                                    {"scenario", "two-boxes"},
                                    {"world", "sim"},
                                    {"seed", seed},
                                    {"real_time_factor", 0},
                                    {"frame_rate", 30}})
                                  .dump());
    EXPECT_EQ(r.status, 202) << r.body;
    ids.insert(r.json()["id"].get<int>());
  }
  return ids;
}

void subscribe_to_streams(WsTestClient& c, const std::map<std::string, std::uint32_t>& ids) {
  c.send_text(json({{"op", "subscribe"},
                    {"subscriptions",
                     {{{"id", 1}, {"channelId", ids.at("/camera")}},
                      {{"id", 2}, {"channelId", ids.at("/belief")}},
                      {{"id", 3}, {"channelId", ids.at("/plan/trace")}}}}})
                  .dump());
}

// A client that stops reading: the server drops its stale frames and tells it, while a client
// that reads keeps receiving every task's status on time.
// (Its own server, whose slow-client timeout no loaded machine reaches: what is tested here is
// the dropping and the notice, not the close.)
TEST(WebSocketLimits, ASlowClientIsToldItLostStaleFramesAndNeverBlocksOthers) {
  ServerProcess server({}, {"--ws-slow-client-ms", "600000"});
  const std::uint16_t port = server.port();
  const auto open = [](WsTestClient& c) {
    c.read_json();  // serverInfo
    const json adv = c.read_json();
    std::map<std::string, std::uint32_t> ids;
    for (const auto& ch : adv["channels"]) ids[ch["topic"]] = ch["id"];
    return ids;
  };
  WsTestClient slow(port, {"foxglove.websocket.v1"}, 4096);
  subscribe_to_streams(slow, open(slow));
  WsTestClient fast(port, {"foxglove.websocket.v1"});
  auto fids = open(fast);
  fast.send_text(
      json({{"op", "subscribe"}, {"subscriptions", {{{"id", 9}, {"channelId", fids["/task/status"]}}}}}).dump());
  sync(slow);
  sync(fast);
  std::set<int> pending = start_streaming_sim_tasks(port);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (!pending.empty() && std::chrono::steady_clock::now() < deadline) {
    auto f = fast.read(std::chrono::milliseconds(20000));
    ASSERT_TRUE(f) << "the fast client stopped receiving";
    if (!f->binary) continue;
    const DataFrame d = decode_data(f->data);
    if (d.payload["status"] == "SUCCEEDED") pending.erase(d.payload["id"].get<int>());
  }
  EXPECT_TRUE(pending.empty());

  // Now the slow client reads what is left: a status about the dropped frames among them.
  bool told = false;
  while (auto f = slow.read(std::chrono::milliseconds(1500))) {
    if (f->binary) continue;
    const json s = json::parse(f->data);
    if (s["op"] == "status" && s.value("id", "") == "dropped-messages") told = true;
  }
  EXPECT_TRUE(told);
  EXPECT_EQ(http(port, "GET", "/healthz").status, 200);
}

// A client that takes no message for longer than the slow-client timeout while its queue
// overflows is closed: it holds no queue, no socket and no subscriptions any more.
TEST(WebSocketLimits, AClientThatStopsReadingIsClosedAfterTheSlowClientTimeout) {
  ServerProcess server({}, {"--ws-slow-client-ms", "500"});
  WsTestClient slow(server.port(), {"foxglove.websocket.v1"}, 4096);
  slow.read_json();  // serverInfo
  const json adv = slow.read_json();
  std::map<std::string, std::uint32_t> ids;
  for (const auto& ch : adv["channels"]) ids[ch["topic"]] = ch["id"];
  subscribe_to_streams(slow, ids);
  for (int id : start_streaming_sim_tasks(server.port())) wait_task(server.port(), id, std::chrono::seconds(60));
  // What was in the socket buffers comes out, then the connection ends.
  bool closed = false;
  try {
    while (slow.read(std::chrono::milliseconds(3000))) {}
  } catch (const std::runtime_error&) { closed = true; }
  EXPECT_TRUE(closed) << "the server kept a client that took nothing while its queue overflowed";
  EXPECT_EQ(http(server.port(), "GET", "/healthz").status, 200);
}

// A client that sends more messages than its rate allows is told so and closed; another client
// is untouched.
TEST(WebSocketLimits, AMessageFloodIsRefusedWithAStatusAndAClose) {
  ServerProcess server({}, {"--ws-message-burst", "50", "--ws-messages-per-second", "10"});
  WsTestClient flood(server.port(), {"foxglove.websocket.v1"});
  WsTestClient calm(server.port(), {"foxglove.websocket.v1"});
  for (WsTestClient* c : {&flood, &calm}) {
    c->read_json();
    c->read_json();
  }
  bool refused = false, closed = false;
  try {
    for (int i = 0; i < 200; ++i) flood.send_text(json({{"op", "unsubscribe"}, {"subscriptionIds", {i}}}).dump());
    while (auto f = flood.read(std::chrono::milliseconds(3000))) {
      if (f->binary) continue;
      const json s = json::parse(f->data);
      if (s["op"] == "status" && s.value("id", "") == "rate-limited") refused = true;
    }
  } catch (const std::runtime_error&) { closed = true; }
  EXPECT_TRUE(refused);
  EXPECT_TRUE(closed);
  calm.send_text(json({{"op", "aspectlab.test.ping"}}).dump());
  const json answer = calm.read_json();
  EXPECT_EQ(answer["op"], "status");
}

}  // namespace
}  // namespace aspectlab::testing
