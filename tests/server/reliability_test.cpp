// The server's promises that are about time, against a real server on loopback: cancel heard
// within 100 ms, SIGTERM obeyed within 5 s, a flood of idle sockets under a small descriptor
// limit not stopping /healthz. ctest runs these alone (RUN_SERIAL): a bound on milliseconds
// says nothing on a machine that other tests keep busy.
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <future>
#include <sstream>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "db/sql.hpp"
#include "test_client.hpp"

namespace aspectlab::testing {
namespace {

using nlohmann::json;
using Ms = std::chrono::duration<double, std::milli>;

// Polls the task until it leaves RUNNING; the milliseconds from `asked` to then.
double ms_until_not_running(std::uint16_t port, const std::string& id, std::chrono::steady_clock::time_point asked,
                            json& task) {
  for (;;) {
    task = http(port, "GET", "/api/v1/tasks/" + id).json();
    if (task["status"] != "RUNNING") return Ms(std::chrono::steady_clock::now() - asked).count();
    if (std::chrono::steady_clock::now() - asked > std::chrono::seconds(5)) return 1e9;  // never heard
  }
}

// A POMDP-planner task cancelled while it solves its policy (a fresh store: nothing cached)
// ends within 100 ms, its trial is recorded cancelled, and the cut-short policy is not kept.
TEST(ApiCancel, APomdpTaskCancelledWhileSolvingEndsWithin100Ms) {
  const auto db = std::filesystem::temp_directory_path() / ("aspectlab-cancel-" + std::to_string(getpid()) + ".db");
  std::filesystem::remove(db);
  {
    ServerProcess server(db);
    const HttpResult r = http(server.port(), "POST", "/api/v1/tasks",
                              R"({"kind":"recognize","scenario":"two-boxes","planner":"pomdp","seed":5})");
    ASSERT_EQ(r.status, 202) << r.body;
    const std::string id = std::to_string(r.json()["id"].get<int>());
    json t;
    for (int i = 0; i < 3000; ++i) {  // until the solver reports its bounds
      t = http(server.port(), "GET", "/api/v1/tasks/" + id).json();
      if (t["progress"].contains("solver")) break;
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
    ASSERT_EQ(t["status"], "RUNNING") << t.dump();
    ASSERT_TRUE(t["progress"].contains("solver")) << t.dump();
    const auto asked = std::chrono::steady_clock::now();
    ASSERT_EQ(http(server.port(), "POST", "/api/v1/tasks/" + id + ":cancel").status, 202);
    EXPECT_LT(ms_until_not_running(server.port(), id, asked, t), 100.0);
    EXPECT_EQ(t["status"], "CANCELLED") << t.dump();
    const json trial = http(server.port(), "GET", "/api/v1/trials/" + std::to_string(t["trial_id"].get<int>())).json();
    EXPECT_EQ(trial["status"], "CANCELLED");
    EXPECT_EQ(trial["result"]["actions"], 0);
  }
  aspectlab::db::Connection c(db.string());
  aspectlab::db::Statement q(c, "SELECT count(*) FROM policies");
  ASSERT_TRUE(q.step());
  EXPECT_EQ(q.int64(0), 0);  // a solve cut short is not a policy to reuse
  for (const std::string suffix : {"", "-wal", "-shm"}) std::filesystem::remove(db.string() + suffix);
}

// A sim task paced to a twentieth of real time spends most of its time waiting on the clock:
// the wait is on the cancel token, so cancel is heard within 100 ms; and SIGTERM ends the
// server within 5 s while such a task runs.
TEST(ApiCancel, ASlowPacedSimTaskIsCancelledWithin100MsAndSigtermStopsTheServer) {
  ServerProcess server;
  const auto slow = [&] {
    const HttpResult r =
        http(server.port(), "POST", "/api/v1/tasks",
             R"({"kind":"recognize","scenario":"two-boxes","world":"sim","real_time_factor":0.05,"seed":3})");
    EXPECT_EQ(r.status, 202) << r.body;
    const std::string id = std::to_string(r.json()["id"].get<int>());
    for (int i = 0; i < 500 && http(server.port(), "GET", "/api/v1/tasks/" + id).json()["status"] != "RUNNING"; ++i)
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    std::this_thread::sleep_for(std::chrono::milliseconds(300));  // into its pacing
    return id;
  };
  const std::string id = slow();
  const auto asked = std::chrono::steady_clock::now();
  ASSERT_EQ(http(server.port(), "POST", "/api/v1/tasks/" + id + ":cancel").status, 202);
  json t;
  EXPECT_LT(ms_until_not_running(server.port(), id, asked, t), 100.0);
  EXPECT_EQ(t["status"], "CANCELLED") << t.dump();
  slow();
  EXPECT_TRUE(server.terminate(std::chrono::seconds(5)));
}

// CPU seconds the process has used (user + system), from /proc.
double cpu_seconds(int pid) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/stat");
  std::string line;
  std::getline(in, line);
  std::istringstream fields(line.substr(line.rfind(')') + 2));  // after "pid (comm) "
  std::string f;
  long utime = 0, stime = 0;
  for (int i = 3; i <= 15 && fields >> f; ++i) {
    if (i == 14) utime = std::stol(f);
    if (i == 15) stime = std::stol(f);
  }
  return double(utime + stime) / double(sysconf(_SC_CLK_TCK));
}

// GET /healthz on a new connection, given at most `patience`; the status, or 0 if no answer.
int healthz_within(std::uint16_t port, std::chrono::seconds patience) {
  auto answer = std::make_shared<std::promise<int>>();
  auto got = answer->get_future();
  std::thread([port, answer] {
    try {
      answer->set_value(http(port, "GET", "/healthz").status);
    } catch (...) { answer->set_value(-1); }
  }).detach();  // a server that never answers would hold it; the test has failed then anyway
  return got.wait_for(patience) == std::future_status::ready ? got.get() : 0;
}

// More idle sockets than the server has descriptors: it neither spins nor stops answering. At
// its connection cap it closes the longest-idle connection to make room for a new one.
TEST(Connections, FourHundredIdleSocketsUnderADescriptorLimitOf256LeaveHealthzAnswering) {
  ServerProcess server({}, {}, 256);
  std::vector<int> idle;
  for (int i = 0; i < 400; ++i) {
    const int fd = socket(AF_INET, SOCK_STREAM, 0);
    ASSERT_GE(fd, 0);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_port = htons(server.port());
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    ASSERT_EQ(connect(fd, reinterpret_cast<sockaddr*>(&a), sizeof a), 0) << "socket " << i;
    idle.push_back(fd);
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(500));  // the server takes in what it can
  const double cpu_before = cpu_seconds(server.pid());
  for (int i = 0; i < 5; ++i) EXPECT_EQ(healthz_within(server.port(), std::chrono::seconds(2)), 200) << "request " << i;
  std::this_thread::sleep_for(std::chrono::seconds(2));
  const double cpu = cpu_seconds(server.pid()) - cpu_before;
  EXPECT_LT(cpu, 0.5) << "CPU seconds in ~2 s with 400 idle sockets: the server spins";
  for (int fd : idle) close(fd);
  EXPECT_EQ(healthz_within(server.port(), std::chrono::seconds(2)), 200);
  EXPECT_TRUE(server.alive());
}

}  // namespace
}  // namespace aspectlab::testing
