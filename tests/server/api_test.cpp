// Every REST route and every error class, against a real server over loopback.
#include <thread>

#include <gtest/gtest.h>

#include <set>

#include <map>

#include "db/migrations.hpp"
#include "db/sql.hpp"
#include "server/problem.hpp"
#include "test_client.hpp"

namespace aspectlab::testing {
namespace {

using nlohmann::json;

class Api : public SharedServerTest<Api> {
 protected:
  static int trial_count() {
    int n = 0;
    std::string token;
    for (;;) {
      const json page =
          http(port(), "GET", "/api/v1/trials?page_size=200" + (token.empty() ? "" : "&page_token=" + token)).json();
      n += int(page["trials"].size());
      if (page["next_page_token"].is_null()) return n;
      token = page["next_page_token"];
    }
  }
};

void expect_problem(const HttpResult& r, int status, const std::string& code, const std::string& pointer = "") {
  EXPECT_EQ(r.status, status) << r.body;
  EXPECT_EQ(r.header("content-type"), "application/problem+json") << r.body;
  const json p = json::parse(r.body);
  EXPECT_EQ(p["status"], status);
  EXPECT_EQ(p["code"], code) << r.body;
  EXPECT_EQ(p["title"], aspectlab::server::status_phrase(status));  // RFC 9457 with type about:blank
  EXPECT_TRUE(p["detail"].is_string() && !p["detail"].get<std::string>().empty());
  if (!pointer.empty()) EXPECT_EQ(p.value("pointer", ""), pointer) << r.body;
}

TEST_F(Api, HealthzReportsTheSchemaAndScenarios) {
  const HttpResult r = http(port(), "GET", "/healthz");
  ASSERT_EQ(r.status, 200);
  const json j = r.json();
  EXPECT_EQ(j["status"], "ok");
  EXPECT_EQ(j["schema_version"], int(aspectlab::db::sqlite_migrations().size()));
  EXPECT_EQ(j["scenarios"], json::array({"four-objects", "mallet", "two-boxes"}));
}

TEST_F(Api, ServesTheOpenApiDocument) {
  const HttpResult r = http(port(), "GET", "/api/openapi.json");
  ASSERT_EQ(r.status, 200);
  EXPECT_EQ(r.json()["openapi"], "3.1.0");
}

TEST_F(Api, ListsScenariosAndPlanners) {
  const json s = http(port(), "GET", "/api/v1/scenarios").json();
  std::map<std::string, json> by_name;
  for (const auto& e : s["scenarios"]) by_name[e["name"]] = e;
  ASSERT_EQ(by_name.size(), 3u);  // every model under data/models
  const json& boxes = by_name.at("two-boxes");
  EXPECT_EQ(boxes["objects"], json::array({"box1", "box2"}));
  EXPECT_GT(boxes["model_id"].get<int>(), 0);
  EXPECT_EQ(boxes["worlds"], json::array({"model", "sim"}));  // data/scenes/two-boxes.json
  EXPECT_EQ(by_name.at("mallet")["worlds"], json::array({"model", "sim"}));
  EXPECT_EQ(by_name.at("four-objects")["objects"], json::array({"crimper", "mallet", "hammer", "toy"}));
  const json p = http(port(), "GET", "/api/v1/planners").json();
  std::set<std::string> names;
  for (const auto& e : p["planners"]) names.insert(e["name"]);
  EXPECT_TRUE(names.count("mi") && names.count("random"));
  EXPECT_EQ(p["filters"][0]["name"], "bayes");
}

TEST_F(Api, ARecognitionTaskRunsToAStoredTrialWithItsResult) {
  const HttpResult r = http(port(), "POST", "/api/v1/tasks",
                            R"({"kind":"recognize","scenario":"two-boxes","planner":"mi","object":"box2","seed":7})");
  ASSERT_EQ(r.status, 202) << r.body;
  const json accepted = r.json();
  EXPECT_EQ(r.header("location"), "/api/v1/tasks/" + std::to_string(accepted["id"].get<int>()));

  const json task = wait_task(port(), accepted["id"]);
  ASSERT_EQ(task["status"], "SUCCEEDED") << task.dump();
  ASSERT_TRUE(task["trial_id"].is_number());
  const json trial = http(port(), "GET", "/api/v1/trials/" + std::to_string(task["trial_id"].get<int>())).json();
  EXPECT_EQ(trial["status"], "SUCCEEDED");
  EXPECT_EQ(trial["scenario"], "two-boxes");
  EXPECT_EQ(trial["planner"], "mi");
  EXPECT_EQ(trial["root_seed"], 7);
  EXPECT_EQ(trial["parameters"]["object"], "box2");
  EXPECT_FALSE(trial["git_version"].get<std::string>().empty());
  EXPECT_FALSE(trial["host"].get<std::string>().empty());
  const json result = trial["result"];
  EXPECT_EQ(result["truth"], "box2");
  EXPECT_EQ(result["recognized"], "box2");
  EXPECT_EQ(result["correct"], true);
  EXPECT_GE(result["actions"].get<int>(), 1);

  const json steps = http(port(), "GET", "/api/v1/trials/" + std::to_string(trial["id"].get<int>()) + "/steps").json();
  ASSERT_EQ(int(steps["steps"].size()), result["actions"].get<int>() + 1);
  EXPECT_TRUE(steps["steps"][0]["action"].is_null());
  const json last = steps["steps"].back();
  EXPECT_GE(last["belief"]["objects"]["box2"].get<double>(), 0.99);
  EXPECT_EQ(last["scores"].size(), 10u);  // MI of every candidate action

  // The same seed replays the same trial.
  const json again = wait_task(
      port(), start({{"kind", "recognize"}, {"scenario", "two-boxes"}, {"object", "box2"}, {"seed", 7}})["id"]);
  const json steps2 =
      http(port(), "GET", "/api/v1/trials/" + std::to_string(again["trial_id"].get<int>()) + "/steps").json();
  EXPECT_EQ(steps2["steps"], steps["steps"]);

  const json tasks = http(port(), "GET", "/api/v1/tasks").json();
  EXPECT_GE(tasks["tasks"].size(), 2u);
}

// Two sim-world tasks at once, on the server's two workers: both finish, each the trial its seed
// gives alone (the server aborted in ODE before each world had its own threading).
TEST_F(Api, TwoSimTasksAtOnceEachRunTheTrialTheirSeedGives) {
  const auto sim_task = [](int seed) {
    return json{{"kind", "recognize"}, {"scenario", "two-boxes"}, {"world", "sim"}, {"object", "box1"},
                {"seed", seed},        {"real_time_factor", 0}};
  };
  const auto steps_of = [&](const json& task) {
    EXPECT_EQ(task["status"], "SUCCEEDED") << task.dump();
    json steps =
        http(port(), "GET", "/api/v1/trials/" + std::to_string(task["trial_id"].get<int>()) + "/steps").json()["steps"];
    for (auto& s : steps) s.erase("t_ms");  // when it ran, not what it did
    return steps;
  };
  const json alone = steps_of(wait_task(port(), start(sim_task(21))["id"], std::chrono::seconds(60)));
  ASSERT_FALSE(alone.empty());
  for (int round = 0; round < 3; ++round) {
    const json a = start(sim_task(21)), b = start(sim_task(22));
    const json ta = wait_task(port(), a["id"], std::chrono::seconds(60)),
               tb = wait_task(port(), b["id"], std::chrono::seconds(60));
    EXPECT_EQ(steps_of(ta), alone) << "round " << round;
    EXPECT_FALSE(steps_of(tb).empty());
  }
  EXPECT_EQ(http(port(), "GET", "/healthz").status, 200);
}

// The issue's load: four sim tasks and two mallet-lift experiments at once on four workers,
// ten rounds. Nothing aborts, every task succeeds, and each sim trial is the one its seed gives
// alone (ODE's state is per world).
TEST(ApiConcurrency, FourSimTasksAndTwoExperimentsAtOnceForTenRounds) {
  ServerProcess server({}, {"--workers", "4"});
  const auto post = [&](const json& body) {
    const HttpResult r = http(server.port(), "POST", "/api/v1/tasks", body.dump());
    EXPECT_EQ(r.status, 202) << r.body;
    return r.json()["id"].get<std::int64_t>();
  };
  const auto sim = [](int seed) {
    return json{{"kind", "recognize"}, {"scenario", "two-boxes"}, {"world", "sim"},
                {"seed", seed},        {"real_time_factor", 0},   {"frame_rate", 0}};
  };
  const json lift = {{"kind", "experiment"}, {"name", "mallet-lift"}};
  const auto actions_of = [&](std::int64_t id) {
    const json t = wait_task(server.port(), id, std::chrono::seconds(120));
    EXPECT_EQ(t["status"], "SUCCEEDED") << t.dump();
    if (!t.contains("trial_id") || !t["trial_id"].is_number()) return json();
    json actions = json::array();
    const json steps =
        http(server.port(), "GET", "/api/v1/trials/" + std::to_string(t["trial_id"].get<int>()) + "/steps").json();
    for (const auto& s : steps["steps"]) actions.push_back(s["action"]);
    return actions;
  };
  std::map<int, json> alone;
  for (int seed = 1; seed <= 4; ++seed) alone[seed] = actions_of(post(sim(seed)));
  for (int round = 0; round < 10; ++round) {
    std::vector<std::int64_t> sims, lifts;
    for (int seed = 1; seed <= 4; ++seed) sims.push_back(post(sim(seed)));
    for (int k = 0; k < 2; ++k) lifts.push_back(post(lift));
    for (int seed = 1; seed <= 4; ++seed) EXPECT_EQ(actions_of(sims[seed - 1]), alone[seed]) << "round " << round;
    for (const std::int64_t id : lifts) {
      const json t = wait_task(server.port(), id, std::chrono::seconds(120));
      EXPECT_EQ(t["status"], "SUCCEEDED") << t.dump();
    }
    ASSERT_TRUE(server.alive()) << "round " << round;
  }
}

TEST_F(Api, APomdpTaskSolvesOncePerModelAndRecognisesByItsRecognizeAction) {
  const json first = wait_task(port(),
                               start({{"kind", "recognize"},
                                      {"scenario", "two-boxes"},
                                      {"planner", "pomdp"},
                                      {"object", "box1"},
                                      {"seed", 11}})["id"],
                               std::chrono::seconds(60));
  ASSERT_EQ(first["status"], "SUCCEEDED") << first.dump();
  const json trial = http(port(), "GET", "/api/v1/trials/" + std::to_string(first["trial_id"].get<int>())).json();
  EXPECT_EQ(trial["result"]["stop_reason"], "recognized");
  const json steps = http(port(), "GET", "/api/v1/trials/" + std::to_string(trial["id"].get<int>()) + "/steps").json();
  const json last = steps["steps"].back();
  EXPECT_EQ(last["action"], "RECOGNIZE-" + trial["result"]["recognized"].get<std::string>());
  EXPECT_TRUE(last["scores"].contains("RECOGNIZE-box1"));  // the value of every action, recognitions included
  EXPECT_TRUE(last["scores"].contains("PULL"));

  // The policy is stored with the model version; a second task reuses it.
  const json second = wait_task(port(), start({{"kind", "recognize"},
                                               {"scenario", "two-boxes"},
                                               {"planner", "pomdp"},
                                               {"object", "box2"},
                                               {"seed", 12}})["id"]);
  ASSERT_EQ(second["status"], "SUCCEEDED");
  aspectlab::db::Connection c(server_->db());
  aspectlab::db::Statement q(c, "SELECT count(*) FROM policies");
  ASSERT_TRUE(q.step());
  EXPECT_EQ(q.int64(0), 1);
}

TEST_F(Api, AnExperimentTaskRunsAndReturnsItsFindings) {
  const HttpResult r = http(port(), "POST", "/api/v1/tasks",
                            R"({"kind": "experiment", "name": "mallet-lift", "model": "mallet-handmade", "seed": 1})");
  ASSERT_EQ(r.status, 202) << r.body;
  const json t = wait_task(port(), r.json()["id"]);
  ASSERT_EQ(t["status"], "SUCCEEDED") << t.dump();
  ASSERT_EQ(t["result"]["runs"].size(), 2u);
  EXPECT_EQ(t["result"]["runs"][0]["plan"], json::array({"GRASP-red", "LIFT"}));
  // Its trials are in the server's store, like any other.
  const json trials = http(port(), "GET", "/api/v1/trials?planner=atg").json();
  EXPECT_EQ(trials["trials"].size(), 2u);
  expect_problem(http(port(), "POST", "/api/v1/tasks", R"({"kind": "experiment", "name": "dance"})"), 422,
                 "unknown_experiment", "/name");
  // A model over HTTP is a name or an id, never a path on the server.
  expect_problem(http(port(), "POST", "/api/v1/tasks",
                      R"({"kind": "experiment", "name": "mallet-lift", "model": "../../etc/passwd"})"),
                 422, "invalid_value", "/model");
  // searchtrack learns a skill: it declares no model.
  expect_problem(
      http(port(), "POST", "/api/v1/tasks", R"({"kind": "experiment", "name": "searchtrack", "model": "mallet"})"), 422,
      "unknown_field", "/model");
  // Every registered experiment is a task now, box-goal included, checked by its declaration.
  expect_problem(http(port(), "POST", "/api/v1/tasks", R"({"kind": "experiment", "name": "box-goal", "trials": 0})"),
                 422, "invalid_value", "/trials");
  // A model that is not there is refused when the task is asked for, naming it and no folder.
  const HttpResult missing = http(port(), "POST", "/api/v1/tasks",
                                  R"({"kind":"experiment","name":"visual-recognition","model":"no-such-model"})");
  expect_problem(missing, 422, "unknown_model", "/model");
  EXPECT_NE(missing.body.find("no-such-model"), std::string::npos) << missing.body;
  EXPECT_EQ(missing.body.find(ASPECTLAB_SOURCE_DIR), std::string::npos) << missing.body;
}

// An experiment run as a task is stored with its findings, which the experiments listing serves
// (what the planner comparison page reads), linked to its trials.
TEST_F(Api, AStoredExperimentIsServedWithItsFindingsAndItsTrials) {
  const json t = wait_task(port(), start({{"kind", "experiment"},
                                          {"name", "box-recognition"},
                                          {"planner", "random"},
                                          {"trials", 12},
                                          {"seed", 3}})["id"]);
  ASSERT_EQ(t["status"], "SUCCEEDED") << t.dump();
  const json page = http(port(), "GET", "/api/v1/experiments?name=box-recognition&page_size=200").json();
  json found;
  for (const auto& e : page["experiments"])
    if (e["parameters"]["planner"] == "random" && e["parameters"]["seed"] == 3 && e["parameters"]["trials"] == 12)
      found = e;
  ASSERT_FALSE(found.is_null()) << page.dump();
  EXPECT_EQ(found["status"], "SUCCEEDED");
  EXPECT_EQ(found["trials"], 12);
  EXPECT_EQ(found["summary"], t["result"]) << "the stored findings are the task's";
  const json one = http(port(), "GET", found["links"]["self"].get<std::string>()).json();
  EXPECT_EQ(one, found);
  // The histogram of actions per trial counts every trial once.
  int histogram_trials = 0;
  for (const auto& n : one["summary"]["actions_histogram"]) histogram_trials += n.get<int>();
  EXPECT_EQ(histogram_trials, 12);
  const json trials = http(port(), "GET", found["links"]["trials"].get<std::string>() + "&page_size=200").json();
  EXPECT_EQ(trials["trials"].size(), 12u);
  for (const auto& x : trials["trials"]) EXPECT_EQ(x["experiment_id"], found["id"]);
  expect_problem(http(port(), "GET", "/api/v1/experiments/999999"), 404, "not_found");
  expect_problem(http(port(), "GET", "/api/v1/experiments?page_token=garbage"), 400, "invalid_page_token");
  expect_problem(http(port(), "GET", "/api/v1/experiments?planner=mi"), 400, "unknown_parameter");
}

TEST_F(Api, VisualRecognitionRunsAsATaskWithBothConfusionMatrices) {
  const json t =
      wait_task(port(), start({{"kind", "experiment"}, {"name", "visual-recognition"}, {"trials", 4}})["id"]);
  ASSERT_EQ(t["status"], "SUCCEEDED") << t.dump();
  for (const char* c : {"visual", "manual"}) {
    EXPECT_EQ(t["result"][c]["trials"], 4);
    EXPECT_EQ(t["result"][c]["confusion"].size(), 4u);
  }
  EXPECT_EQ(http(port(), "GET", "/api/v1/trials?scenario=four-objects").json()["trials"].size(), 8u);
}

// In the sim world the particle filter tracks where the box is; its steps say so.
TEST_F(Api, ASimTrialWithParticlesRecordsWhereTheBoxWasSeenAndEstimated) {
  const json t = wait_task(port(), start({{"kind", "recognize"},
                                          {"scenario", "two-boxes"},
                                          {"world", "sim"},
                                          {"belief", "particles"},
                                          {"seed", 4},
                                          {"real_time_factor", 0}})["id"]);
  ASSERT_EQ(t["status"], "SUCCEEDED") << t.dump();
  const json steps =
      http(port(), "GET", "/api/v1/trials/" + std::to_string(t["trial_id"].get<int>()) + "/steps").json()["steps"];
  ASSERT_FALSE(steps.empty());
  for (const auto& s : steps) {
    ASSERT_TRUE(s.contains("measured_xy")) << s.dump();
    ASSERT_TRUE(s.contains("pose")) << s.dump();
    EXPECT_NEAR(s["pose"]["mean_xy"][1].get<double>(), s["measured_xy"][1].get<double>(), 0.06);
  }
}

// A stored sim trial replays as it streamed: per stored step one /belief, /plan/trace and /atg
// message, its stored camera frames as /camera and /scene, all timed by simulated time.
TEST_F(Api, AStoredSimTrialReplaysItsStepsAndFramesOnTheLiveChannels) {
  const json t = wait_task(port(), start({{"kind", "recognize"},
                                          {"scenario", "two-boxes"},
                                          {"world", "sim"},
                                          {"seed", 5},
                                          {"frame_rate", 5},
                                          {"real_time_factor", 0}})["id"]);
  ASSERT_EQ(t["status"], "SUCCEEDED") << t.dump();
  const std::string trial = "/api/v1/trials/" + std::to_string(t["trial_id"].get<int>());
  const json steps = http(port(), "GET", trial + "/steps").json()["steps"];
  const HttpResult r = http(port(), "GET", trial + "/messages");
  ASSERT_EQ(r.status, 200) << r.body.substr(0, 300);
  const json m = r.json();
  std::map<std::string, std::string> schema_of;
  for (const auto& c : m["channels"]) schema_of[c["topic"]] = c["schema_name"];
  EXPECT_EQ(schema_of, (std::map<std::string, std::string>{{"/atg", "aspectlab.AtgState"},
                                                           {"/belief", "aspectlab.Belief"},
                                                           {"/camera", "foxglove.CompressedImage"},
                                                           {"/plan/trace", "aspectlab.PlanTraceStep"},
                                                           {"/scene", "foxglove.SceneUpdate"}}));
  std::map<std::string, std::vector<json>> by_topic;
  std::uint64_t previous = 0;
  for (const auto& msg : m["messages"]) {
    const std::uint64_t time = msg["time_ns"];
    EXPECT_GE(time, previous) << "messages out of time order";
    previous = time;
    by_topic[msg["topic"]].push_back(msg["data"]);
  }
  ASSERT_EQ(by_topic["/belief"].size(), steps.size());
  ASSERT_EQ(by_topic["/atg"].size(), steps.size());
  ASSERT_EQ(by_topic["/plan/trace"].size(), steps.size() + 1);  // and the closing result
  for (std::size_t k = 0; k < steps.size(); ++k) {
    EXPECT_EQ(by_topic["/belief"][k]["step"], k);
    EXPECT_EQ(by_topic["/belief"][k]["objects"], steps[k]["belief"]["objects"]);
    EXPECT_EQ(by_topic["/plan/trace"][k]["step"], steps[k]);
    EXPECT_TRUE(steps[k].contains("world_time_s")) << "a sim step carries the world's clock";
  }
  EXPECT_EQ(by_topic["/plan/trace"].back()["result"], http(port(), "GET", trial).json()["result"]);
  // Frames: some per action at 5 per simulated second; each a JPEG with the task that made it.
  ASSERT_GE(by_topic["/camera"].size(), steps.size());
  EXPECT_EQ(by_topic["/scene"].size(), by_topic["/camera"].size());
  for (const auto& c : by_topic["/camera"]) {
    EXPECT_EQ(c["format"], "jpeg");
    EXPECT_EQ(c["data"].get<std::string>().rfind("/9j/", 0), 0u) << "base64 of a JPEG starts with /9j/";
    EXPECT_EQ(c["task_id"], t["id"]);
  }
  EXPECT_EQ(http(port(), "GET", "/api/v1/trials/999999/messages").status, 404);
}

TEST_F(Api, ServesTheAtgOfAStoredModel) {
  const json scenarios = http(port(), "GET", "/api/v1/scenarios").json();
  int mallet = 0;
  for (const auto& s : scenarios["scenarios"])
    if (s["name"] == "mallet") mallet = s["model_id"];
  ASSERT_GT(mallet, 0);
  const HttpResult r = http(port(), "GET", "/api/v1/models/" + std::to_string(mallet) + "/atg?object=mallet");
  ASSERT_EQ(r.status, 200) << r.body;
  const json g = r.json();
  EXPECT_EQ(g["format"], "aspectlab.atg/1");
  // The graph is the stored model's (the learned default): every edge between two of its nodes,
  // weighted as the model's P(x' | x, a, o) says.
  const json body = http(port(), "GET", "/api/v1/models/" + std::to_string(mallet)).json()["model"];
  std::set<std::string> nodes;
  for (const auto& n : g["nodes"]) nodes.insert(n["aspect"].get<std::string>());
  EXPECT_FALSE(nodes.empty());
  EXPECT_LE(nodes.size(), body["aspects"].size());
  ASSERT_FALSE(g["edges"].empty());
  const json& transitions = body["objects"][0]["transitions"];
  for (const auto& e : g["edges"]) {
    EXPECT_TRUE(nodes.count(e["from"].get<std::string>()) && nodes.count(e["to"].get<std::string>())) << e.dump();
    const std::string a = e["action"], from = e["from"], to = e["to"];
    const double p = from == to && !transitions.value(a, json::object()).contains(from)
                         ? 1.0  // identity rows are left out of the file
                         : transitions[a][from][to].get<double>();
    EXPECT_NEAR(e["p"].get<double>(), p, 1e-12) << e.dump();
  }
  // A higher threshold prunes more edges.
  const json pruned = http(port(), "GET", "/api/v1/models/" + std::to_string(mallet) + "/atg?min_percent=99").json();
  EXPECT_LT(pruned["edges"].size(), g["edges"].size());
  expect_problem(http(port(), "GET", "/api/v1/models/" + std::to_string(mallet) + "/atg?object=anvil"), 400,
                 "invalid_parameter");
  expect_problem(http(port(), "GET", "/api/v1/models/9999/atg"), 404, "not_found");
}

TEST_F(Api, ASeedIsDrawnWhenNoneIsGivenAndRecorded) {
  const json t = wait_task(port(), start({{"kind", "recognize"}, {"scenario", "two-boxes"}})["id"]);
  ASSERT_EQ(t["status"], "SUCCEEDED");
  EXPECT_TRUE(t["request"]["seed"].is_number_unsigned());
  const json trial = http(port(), "GET", "/api/v1/trials/" + std::to_string(t["trial_id"].get<int>())).json();
  EXPECT_EQ(trial["root_seed"], t["request"]["seed"]);
}

TEST_F(Api, CancellingARunningTaskStopsItAndRecordsTheTrialCancelled) {
  const json t = start({{"kind", "recognize"},
                        {"scenario", "two-boxes"},
                        {"seed", 3},
                        {"threshold", 1.0},
                        {"max_actions", 1000},
                        {"step_delay_ms", 200}});
  const std::string id = std::to_string(t["id"].get<int>());
  // Wait until it runs.
  for (int i = 0; i < 200 && http(port(), "GET", "/api/v1/tasks/" + id).json()["status"] != "RUNNING"; ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  const HttpResult c = http(port(), "POST", "/api/v1/tasks/" + id + ":cancel");
  EXPECT_EQ(c.status, 202) << c.body;
  const json done = wait_task(port(), t["id"]);
  EXPECT_EQ(done["status"], "CANCELLED");
  const json trial = http(port(), "GET", "/api/v1/trials/" + std::to_string(done["trial_id"].get<int>())).json();
  EXPECT_EQ(trial["status"], "CANCELLED");
  EXPECT_EQ(trial["result"]["stop_reason"], "cancelled");
  EXPECT_LT(trial["result"]["actions"].get<int>(), 1000);

  expect_problem(http(port(), "POST", "/api/v1/tasks/" + id + ":cancel"), 409, "task_not_cancellable");
  expect_problem(http(port(), "POST", "/api/v1/tasks/99999:cancel"), 404, "not_found");
}

TEST_F(Api, CancellingAQueuedTaskEndsItAtOnce) {
  // Two workers: two slow tasks occupy them, the third waits.
  json slow = {{"kind", "recognize"},
               {"scenario", "two-boxes"},
               {"threshold", 1.0},
               {"max_actions", 1000},
               {"step_delay_ms", 100}};
  const json a = start(slow), b = start(slow), c = start(slow);
  const std::string cid = std::to_string(c["id"].get<int>());
  EXPECT_EQ(http(port(), "GET", "/api/v1/tasks/" + cid).json()["status"], "QUEUED");
  const HttpResult r = http(port(), "POST", "/api/v1/tasks/" + cid + ":cancel");
  EXPECT_EQ(r.status, 200) << r.body;
  EXPECT_EQ(r.json()["status"], "CANCELLED");
  EXPECT_TRUE(r.json()["trial_id"].is_null());  // it never ran, so it has no trial
  for (const json& t : {a, b}) http(port(), "POST", "/api/v1/tasks/" + std::to_string(t["id"].get<int>()) + ":cancel");
  EXPECT_EQ(wait_task(port(), a["id"])["status"], "CANCELLED");
  EXPECT_EQ(wait_task(port(), b["id"])["status"], "CANCELLED");
}

TEST_F(Api, TrialsArePagedAndFiltered) {
  for (int i = 0; i < 3; ++i)
    wait_task(
        port(),
        start({{"kind", "recognize"}, {"scenario", "two-boxes"}, {"planner", "random"}, {"seed", 100 + i}})["id"]);
  const json p1 = http(port(), "GET", "/api/v1/trials?page_size=2").json();
  ASSERT_EQ(p1["trials"].size(), 2u);
  ASSERT_TRUE(p1["next_page_token"].is_string());
  const json p2 =
      http(port(), "GET", "/api/v1/trials?page_size=2&page_token=" + p1["next_page_token"].get<std::string>()).json();
  ASSERT_FALSE(p2["trials"].empty());
  EXPECT_LT(p2["trials"][0]["id"].get<int>(), p1["trials"][1]["id"].get<int>());

  const json random = http(port(), "GET", "/api/v1/trials?planner=random&status=SUCCEEDED&scenario=two-boxes").json();
  ASSERT_GE(random["trials"].size(), 3u);
  for (const auto& t : random["trials"]) {
    EXPECT_EQ(t["planner"], "random");
    EXPECT_EQ(t["status"], "SUCCEEDED");
  }
  EXPECT_TRUE(http(port(), "GET", "/api/v1/trials?scenario=nowhere").json()["trials"].empty());

  expect_problem(http(port(), "GET", "/api/v1/trials?page_size=0"), 400, "invalid_parameter");
  expect_problem(http(port(), "GET", "/api/v1/trials?page_size=abc"), 400, "invalid_parameter");
  expect_problem(http(port(), "GET", "/api/v1/trials?page_token=zzz"), 400, "invalid_page_token");
  expect_problem(http(port(), "GET", "/api/v1/trials?status=DONE"), 400, "invalid_parameter");
  expect_problem(http(port(), "GET", "/api/v1/trials?colour=red"), 400, "unknown_parameter");
  expect_problem(http(port(), "GET", "/api/v1/trials?planner=mi&planner=random"), 400, "invalid_parameter");

  // AIP-158: a page_size above the maximum is clamped; a token serves only the listing that
  // gave it; the last page's next_page_token is null.
  EXPECT_LE(http(port(), "GET", "/api/v1/trials?page_size=5000").json()["trials"].size(), 200u);
  const json f1 = http(port(), "GET", "/api/v1/trials?planner=random&page_size=1").json();
  ASSERT_TRUE(f1["next_page_token"].is_string());
  const std::string token = f1["next_page_token"];
  EXPECT_EQ(http(port(), "GET", "/api/v1/trials?planner=random&page_size=1&page_token=" + token).status, 200);
  expect_problem(http(port(), "GET", "/api/v1/trials?planner=mi&page_size=1&page_token=" + token), 400,
                 "invalid_page_token");
  expect_problem(http(port(), "GET", "/api/v1/trials?page_size=1&page_token=" + token), 400, "invalid_page_token");
  EXPECT_TRUE(http(port(), "GET", "/api/v1/trials?scenario=nowhere").json()["next_page_token"].is_null());
}

TEST_F(Api, ModelsAreServedByVersion) {
  const json list = http(port(), "GET", "/api/v1/models").json();
  ASSERT_GE(list["models"].size(), 2u);
  json m0;
  for (const auto& e : list["models"])
    if (e["name"] == "two-boxes") m0 = e;
  ASSERT_FALSE(m0.is_null());
  EXPECT_EQ(m0["version"], 1);
  const json m = http(port(), "GET", "/api/v1/models/" + std::to_string(m0["id"].get<int>())).json();
  EXPECT_EQ(m["model"]["format"], "aspectlab.model/1");
  EXPECT_EQ(m["model"]["objects"].size(), 2u);
}

TEST_F(Api, UnknownIdsAreNotFound) {
  expect_problem(http(port(), "GET", "/api/v1/tasks/424242"), 404, "not_found");
  expect_problem(http(port(), "GET", "/api/v1/tasks/abc"), 404, "not_found");
  expect_problem(http(port(), "GET", "/api/v1/trials/424242"), 404, "not_found");
  expect_problem(http(port(), "GET", "/api/v1/trials/424242/steps"), 404, "not_found");
  expect_problem(http(port(), "GET", "/api/v1/trials/-1"), 404, "not_found");
  expect_problem(http(port(), "GET", "/api/v1/models/424242"), 404, "not_found");
  expect_problem(http(port(), "GET", "/api/v1/nothing"), 404, "not_found");
}

// Decoded paths and parameters go into problem+json and SQL: bytes that are not UTF-8 are a
// 400 that says where, never a crash; UTF-8 that is well formed is served as any other text.
TEST_F(Api, EscapesThatDecodeToBytesThatAreNotUtf8AreABadRequest) {
  for (const char* target : {"/api/v1/tasks/%ff", "/api/v1/tasks/%C0%AF", "/api/v1/trials/%ED%A0%80",
                             "/api/v1/trials?planner=%F4%90%80%80", "/api/v1/trials?%E2%82=1", "/%ff.js"}) {
    SCOPED_TRACE(target);
    const HttpResult r = http(port(), "GET", target);
    expect_problem(r, 400, "bad_request");
    EXPECT_NE(json::parse(r.body)["detail"].get<std::string>().find("is not UTF-8"), std::string::npos) << r.body;
  }
  const HttpResult e = http(port(), "GET", "/api/v1/tasks/%C3%A9");
  expect_problem(e, 404, "not_found");
  EXPECT_EQ(json::parse(e.body)["instance"], "/api/v1/tasks/\u00e9");
  EXPECT_EQ(http(port(), "GET", "/healthz").status, 200);
}

TEST_F(Api, WrongMethodsAreRefusedWithAllow) {
  const HttpResult r = http(port(), "DELETE", "/api/v1/trials");
  expect_problem(r, 405, "method_not_allowed");
  EXPECT_EQ(r.header("allow"), "GET");
  const HttpResult t = http(port(), "PUT", "/api/v1/tasks", "{}");
  expect_problem(t, 405, "method_not_allowed");
  EXPECT_EQ(t.header("allow"), "GET, POST");
  expect_problem(http(port(), "GET", "/api/v1/tasks/1:cancel"), 405, "method_not_allowed");
}

struct BadTask {
  std::string name, body;
  int status;
  std::string code, pointer;
};

class ApiBadTasks : public Api, public ::testing::WithParamInterface<BadTask> {};

TEST_P(ApiBadTasks, AreRefusedWithAStableCodeAndLeaveNothingBehind) {
  const int before = trial_count();
  const HttpResult r = http(port(), "POST", "/api/v1/tasks", GetParam().body);
  expect_problem(r, GetParam().status, GetParam().code, GetParam().pointer);
  EXPECT_EQ(trial_count(), before);
  EXPECT_EQ(http(port(), "GET", "/healthz").status, 200);
}

INSTANTIATE_TEST_SUITE_P(
    EveryErrorClass, ApiBadTasks,
    ::testing::Values(
        BadTask{"malformed_json", R"({"kind": "recognize", )", 400, "malformed_json", ""},
        BadTask{"not_an_object", R"([1, 2])", 422, "wrong_type", ""},
        BadTask{"missing_kind", R"({"scenario": "two-boxes"})", 422, "missing_field", "/kind"},
        BadTask{"unknown_kind", R"({"kind": "dance", "scenario": "two-boxes"})", 422, "unknown_kind", "/kind"},
        BadTask{"missing_scenario", R"({"kind": "recognize"})", 422, "missing_field", "/scenario"},
        BadTask{"unknown_field", R"({"kind": "recognize", "scenario": "two-boxes", "colour": "red"})", 422,
                "unknown_field", "/colour"},
        BadTask{"wrong_type_seed", R"({"kind": "recognize", "scenario": "two-boxes", "seed": "seven"})", 422,
                "wrong_type", "/seed"},
        BadTask{"wrong_type_scenario", R"({"kind": "recognize", "scenario": 5})", 422, "wrong_type", "/scenario"},
        BadTask{"negative_seed", R"({"kind": "recognize", "scenario": "two-boxes", "seed": -1})", 422, "invalid_value",
                "/seed"},
        BadTask{"huge_seed", R"({"kind": "recognize", "scenario": "two-boxes", "seed": 18446744073709551615})", 422,
                "invalid_value", "/seed"},
        BadTask{"fractional_seed", R"({"kind": "recognize", "scenario": "two-boxes", "seed": 1.5})", 422, "wrong_type",
                "/seed"},
        BadTask{"zero_budget", R"({"kind": "recognize", "scenario": "two-boxes", "max_actions": 0})", 422,
                "invalid_value", "/max_actions"},
        BadTask{"threshold_range", R"({"kind": "recognize", "scenario": "two-boxes", "threshold": 2})", 422,
                "invalid_value", "/threshold"},
        BadTask{"unknown_scenario", R"({"kind": "recognize", "scenario": "three-boxes"})", 422, "unknown_scenario",
                "/scenario"},
        BadTask{"unknown_planner", R"({"kind": "recognize", "scenario": "two-boxes", "planner": "oracle"})", 422,
                "unknown_planner", "/planner"},
        BadTask{"unknown_filter", R"({"kind": "recognize", "scenario": "two-boxes", "filter": "kalman"})", 422,
                "unknown_filter", "/filter"},
        BadTask{"unknown_object", R"({"kind": "recognize", "scenario": "two-boxes", "object": "box9"})", 422,
                "unknown_object", "/object"},
        BadTask{"unknown_world", R"({"kind": "recognize", "scenario": "two-boxes", "world": "moon"})", 422,
                "unknown_world", "/world"},
        BadTask{"unknown_model", R"({"kind": "experiment", "name": "mallet-lift", "model": "nosuch"})", 422,
                "unknown_model", "/model"},
        BadTask{"unknown_belief", R"({"kind": "recognize", "scenario": "two-boxes", "belief": "kalman"})", 422,
                "unknown_filter", "/belief"},
        BadTask{"real_time_factor_too_slow",
                R"({"kind": "recognize", "scenario": "two-boxes", "world": "sim", "real_time_factor": 1e-6})", 422,
                "invalid_value", "/real_time_factor"},
        BadTask{"frame_rate_range",
                R"({"kind": "recognize", "scenario": "two-boxes", "world": "sim", "frame_rate": 500})", 422,
                "invalid_value", "/frame_rate"}),
    [](const auto& info) { return info.param.name; });

// The small ways a request could mean something it does not say.
TEST_F(Api, ABodyWithANulAnEmptyFilterAndAnOverflowingTokenAreRefused) {
  const std::string nul = std::string(R"({"kind":"recognize","scenario":"two-boxes"})") + '\0' + "garbage";
  const auto before = http(port(), "GET", "/api/v1/tasks").json()["tasks"].size();
  expect_problem(http(port(), "POST", "/api/v1/tasks", nul), 400, "malformed_json");
  EXPECT_EQ(http(port(), "GET", "/api/v1/tasks").json()["tasks"].size(), before);
  expect_problem(http(port(), "GET", "/api/v1/trials?planner="), 400, "invalid_parameter");
  expect_problem(http(port(), "GET", "/api/v1/trials?page_token=t9223372036854775808"), 400, "invalid_page_token");
  EXPECT_EQ(http(port(), "GET", "/api/v1/trials?page_token=t9223372036854775807").status, 200);  // the largest id
}

TEST_F(Api, ABodyThatIsNotJsonMediaTypeIsRefused) {
  expect_problem(http(port(), "POST", "/api/v1/tasks", R"({"kind":"recognize","scenario":"two-boxes"})", "text/plain"),
                 415, "unsupported_media_type");
}

TEST_F(Api, AnOversizedBodyIsRefused) {
  const std::string big =
      R"({"kind":"recognize","scenario":"two-boxes","pad":")" + std::string(100 * 1024, 'x') + "\"}";
  const std::string raw =
      "POST /api/v1/tasks HTTP/1.1\r\nHost: x\r\nContent-Type: application/json\r\nContent-Length: " +
      std::to_string(big.size()) + "\r\n\r\n" + big;
  const std::string answer = raw_http(port(), raw);
  EXPECT_EQ(answer.rfind("HTTP/1.1 413", 0), 0u) << answer.substr(0, 200);
  EXPECT_NE(answer.find("\"code\":\"payload_too_large\""), std::string::npos);
  EXPECT_EQ(http(port(), "GET", "/healthz").status, 200);
}

TEST_F(Api, GarbageOnTheSocketGetsA400AndTheServerStaysUp) {
  const std::string answer = raw_http(port(), "NOT HTTP AT ALL\r\n\r\n");
  EXPECT_EQ(answer.rfind("HTTP/1.1 400", 0), 0u) << answer;
  raw_http(port(), std::string("\x00\xff\xfe garbage", 12));
  EXPECT_EQ(http(port(), "GET", "/healthz").status, 200);
}

TEST_F(Api, ServesTheWebAppAndNothingOutsideIt) {
  const HttpResult index = http(port(), "GET", "/");
  EXPECT_EQ(index.status, 200);
  EXPECT_EQ(index.header("content-type"), "text/html; charset=utf-8");
  EXPECT_NE(index.body.find("<title>t</title>"), std::string::npos);
  const HttpResult js = http(port(), "GET", "/assets/app-1234.js");
  EXPECT_EQ(js.status, 200);
  EXPECT_EQ(js.header("content-type"), "text/javascript; charset=utf-8");
  EXPECT_NE(js.header("cache-control").find("immutable"), std::string::npos);
  const HttpResult head = http(port(), "HEAD", "/");
  EXPECT_EQ(head.status, 200);
  EXPECT_EQ(head.header("content-length"), std::to_string(http(port(), "GET", "/").body.size()));  // GET's length
  EXPECT_EQ(head.header("etag"), http(port(), "GET", "/").header("etag"));
  expect_problem(http(port(), "GET", "/../lab.db"), 404, "not_found");
  expect_problem(http(port(), "GET", "/%2e%2e/lab.db"), 404, "not_found");
  expect_problem(http(port(), "GET", "/missing.js"), 404, "not_found");
  expect_problem(http(port(), "POST", "/index.html", "{}"), 405, "method_not_allowed");
}

// The latest report (docs/report, what `aspectlab report` wrote) at /report/, and nothing outside it.
TEST_F(Api, ServesTheLatestReport) {
  const HttpResult page = http(port(), "GET", "/report/");
  ASSERT_EQ(page.status, 200) << page.body;
  EXPECT_EQ(page.header("content-type"), "text/markdown; charset=utf-8");
  EXPECT_NE(page.body.find("<a id=\"figs-4.6-4.7\"></a>"), std::string::npos);
  const HttpResult results = http(port(), "GET", "/report/results.json");
  ASSERT_EQ(results.status, 200);
  EXPECT_TRUE(results.json()["sections"].contains("figs-4.6-4.7"));
  EXPECT_EQ(http(port(), "GET", "/report/figs-4.6-4.7-plans.svg").header("content-type"), "image/svg+xml");
  expect_problem(http(port(), "GET", "/report/../lab.db"), 404, "not_found");
  expect_problem(http(port(), "GET", "/report/.git"), 404, "not_found");
  expect_problem(http(port(), "GET", "/report/missing.md"), 404, "not_found");
}

// An experiment task (here 140 sim trials of visual recognition) heeds cancel too: once in its
// trials it ends within the skill it interrupts, not after its batch. (Its set-up, loading the
// scene and creating the tag detector, ~0.1 s, is not interrupted.)
TEST_F(Api, AnExperimentTaskCancelledWhileRunningEndsWithin100Ms) {
  const json t = start({{"kind", "experiment"}, {"name", "visual-recognition"}, {"trials", 140}, {"seed", 4}});
  const std::string id = std::to_string(t["id"].get<int>());
  json now;
  for (int i = 0; i < 15000; ++i) {  // until it is in its trials (progress every 10th), past its set-up
    now = http(port(), "GET", "/api/v1/tasks/" + id).json();
    if (now["status"] != "QUEUED" && now["progress"].contains("trials_done")) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  ASSERT_EQ(now["status"], "RUNNING") << now.dump();
  ASSERT_TRUE(now["progress"].contains("trials_done")) << now.dump();
  const auto asked = std::chrono::steady_clock::now();
  ASSERT_EQ(http(port(), "POST", "/api/v1/tasks/" + id + ":cancel").status, 202);
  for (;;) {
    now = http(port(), "GET", "/api/v1/tasks/" + id).json();
    if (now["status"] != "RUNNING") break;
    ASSERT_LT(std::chrono::steady_clock::now() - asked, std::chrono::seconds(10)) << "the cancel was not heard";
  }
  const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - asked).count();
  EXPECT_EQ(now["status"], "CANCELLED") << now.dump();
  EXPECT_LT(ms, 100.0);
  std::printf("experiment task cancelled after %.1f ms\n", ms);
}

// A server killed with SIGKILL mid-trial: after a restart on the same file, the trial reads
// FAILED (interrupted) and keeps the steps written before the kill.
TEST(ApiRestart, ATrialRunningWhenTheServerDiedShowsAsInterrupted) {
  const auto db = std::filesystem::temp_directory_path() / ("aspectlab-restart-" + std::to_string(getpid()) + ".db");
  std::filesystem::remove(db);
  ServerProcess a(db);
  const HttpResult r = http(
      a.port(), "POST", "/api/v1/tasks",
      R"({"kind":"recognize","scenario":"two-boxes","seed":5,"threshold":1.0,"max_actions":1000,"step_delay_ms":50})");
  ASSERT_EQ(r.status, 202);
  const std::string id = std::to_string(r.json()["id"].get<int>());
  json t;
  for (int i = 0; i < 300; ++i) {
    t = http(a.port(), "GET", "/api/v1/tasks/" + id).json();
    if (t["progress"].value("step", 0) >= 3) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  ASSERT_EQ(t["status"], "RUNNING");
  const int trial = t["trial_id"];
  a.kill_hard();

  ServerProcess b(db);
  const json after = http(b.port(), "GET", "/api/v1/trials/" + std::to_string(trial)).json();
  EXPECT_EQ(after["status"], "FAILED");
  EXPECT_EQ(after["status_detail"], "interrupted");
  EXPECT_GE(after["steps"].get<int>(), 4);  // steps 0..3 at least were committed
  const json steps = http(b.port(), "GET", "/api/v1/trials/" + std::to_string(trial) + "/steps").json();
  EXPECT_EQ(int(steps["steps"].size()), after["steps"].get<int>());
  std::filesystem::remove(db);
  std::filesystem::remove(db.string() + "-wal");
  std::filesystem::remove(db.string() + "-shm");
}

// Tasks outlive the server: killed with one task running and three queued behind it (one
// worker), a restarted server marks the running one interrupted, runs the queued ones, and
// numbers new tasks after every old one.
TEST(ApiRestart, QueuedTasksComeBackAndNoIdIsGivenTwice) {
  const auto db =
      std::filesystem::temp_directory_path() / ("aspectlab-restart-tasks-" + std::to_string(getpid()) + ".db");
  std::filesystem::remove(db);
  std::vector<std::int64_t> queued;
  std::int64_t running = 0;
  {
    ServerProcess a(db, {"--workers", "1"});
    const auto post = [&](const std::string& body) {
      const HttpResult r = http(a.port(), "POST", "/api/v1/tasks", body);
      EXPECT_EQ(r.status, 202) << r.body;
      return r.json()["id"].get<std::int64_t>();
    };
    running = post(
        R"({"kind":"recognize","scenario":"two-boxes","seed":5,"threshold":1.0,"max_actions":1000,"step_delay_ms":50})");
    for (int seed : {1, 2, 3})
      queued.push_back(post(R"({"kind":"recognize","scenario":"two-boxes","seed":)" + std::to_string(seed) + "}"));
    for (int i = 0;
         i < 300 && http(a.port(), "GET", "/api/v1/tasks/" + std::to_string(running)).json()["status"] != "RUNNING";
         ++i)
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    ASSERT_EQ(http(a.port(), "GET", "/api/v1/tasks/" + std::to_string(queued[0])).json()["status"], "QUEUED");
    a.kill_hard();
  }
  ServerProcess b(db);
  const json interrupted = http(b.port(), "GET", "/api/v1/tasks/" + std::to_string(running)).json();
  EXPECT_EQ(interrupted["status"], "FAILED");
  EXPECT_EQ(interrupted["error"]["code"], "interrupted");
  for (const std::int64_t id : queued) {
    const json t = wait_task(b.port(), id);
    EXPECT_EQ(t["status"], "SUCCEEDED") << t.dump();
    EXPECT_EQ(t["request"]["seed"], id - queued[0] + 1);  // the request it was accepted with
  }
  const HttpResult fresh = http(b.port(), "POST", "/api/v1/tasks", R"({"kind":"recognize","scenario":"two-boxes"})");
  ASSERT_EQ(fresh.status, 202);
  EXPECT_GT(fresh.json()["id"].get<std::int64_t>(), queued.back());
  std::set<std::int64_t> listed;
  const json all = http(b.port(), "GET", "/api/v1/tasks").json();
  for (const auto& t : all["tasks"]) listed.insert(t["id"].get<std::int64_t>());
  EXPECT_TRUE(listed.count(running) && listed.count(queued[0]) && listed.count(queued[2])) << all.dump();
  expect_problem(http(b.port(), "POST", "/api/v1/tasks/" + std::to_string(running) + ":cancel"), 409,
                 "task_not_cancellable");
  std::filesystem::remove(db);
  std::filesystem::remove(db.string() + "-wal");
  std::filesystem::remove(db.string() + "-shm");
}

}  // namespace
}  // namespace aspectlab::testing

namespace aspectlab::testing {
namespace {

// The queue has a bound: past it a task is refused with 503 and a Retry-After, and nothing of
// it is kept; cancelling what was accepted empties the queue again.
TEST(ApiQueue, AFullQueueAnswers503WithRetryAfter) {
  ServerProcess server({}, {"--workers", "1"});
  const std::string slow = R"({"kind":"recognize","scenario":"two-boxes","step_delay_ms":10000,"seed":1})";
  std::vector<std::string> accepted;
  HttpResult refused;
  for (int i = 0; i < 100; ++i) {
    const HttpResult r = http(server.port(), "POST", "/api/v1/tasks", slow);
    if (r.status != 202) {
      refused = r;
      break;
    }
    accepted.push_back(std::to_string(r.json()["id"].get<int>()));
  }
  ASSERT_EQ(refused.status, 503) << "accepted " << accepted.size() << " tasks";
  EXPECT_EQ(refused.header("retry-after"), "5");
  EXPECT_EQ(refused.json()["code"], "queue_full");
  EXPECT_GE(accepted.size(), 64u);
  const json listed = http(server.port(), "GET", "/api/v1/tasks").json();
  EXPECT_EQ(listed["tasks"].size(), accepted.size());  // the refused one left no record
  for (const std::string& id :
       accepted) {  // 200: a queued task is cancelled at once; 202: a running one is asked to stop
    const int status = http(server.port(), "POST", "/api/v1/tasks/" + id + ":cancel").status;
    EXPECT_TRUE(status == 200 || status == 202) << status;
  }
  EXPECT_EQ(wait_task(server.port(), std::stoll(accepted.back()))["status"], "CANCELLED");
}

}  // namespace
}  // namespace aspectlab::testing
