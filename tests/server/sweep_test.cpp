// Sweeps through a real Slurm: the one-node cluster `./lab test` starts (tools/throwaway_slurm.sh,
// its SLURM_CONF in the environment) runs `aspectlab sweep --engine slurm` array tasks into a
// fresh database of the throwaway PostgreSQL cluster. Without SLURM_CONF the suite skips, unless
// ASPECTLAB_REQUIRE_SLURM is set (as ./lab test sets it), when it fails.
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <thread>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "../support/cli_run.hpp"
#include "../support/postgres.hpp"
#include "../support/sharded_runs.hpp"
#include "db/store.hpp"

namespace aspectlab::db {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

class SweepOnSlurm : public ::testing::Test {
 protected:
  void SetUp() override {
    const char* conf = std::getenv("SLURM_CONF");
    const char* required = std::getenv("ASPECTLAB_REQUIRE_SLURM");
    const auto cluster = aspectlab::testing::postgres_for_tests();
    if (!conf || !*conf || !cluster) {
      if (required && *required) FAIL() << "SLURM_CONF and ASPECTLAB_TEST_POSTGRES must be set";
      GTEST_SKIP() << "no Slurm or PostgreSQL for tests (./lab test starts both)";
    }
    const std::string test = ::testing::UnitTest::GetInstance()->current_test_info()->name();
    dir_ = fs::temp_directory_path() / ("aspectlab-sweep-" + std::to_string(getpid()) + "-" + test);
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    where_ = aspectlab::testing::fresh_postgres_database(*cluster, "sweep_" + test);
  }
  void TearDown() override { fs::remove_all(dir_); }

  // Submits the sweep file's JSON; the sweep's id.
  std::int64_t submit(const json& sweep) const {
    const fs::path file = dir_ / "sweep.json";
    std::ofstream(file) << sweep.dump(2);
    const CliRun r =
        run("sweep " + file.string() + " --engine slurm --db '" + where_ + "' --out " + (dir_ / "out").string());
    EXPECT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.err.find("submitted as Slurm array job"), std::string::npos) << r.err;
    return std::stoll(r.out);
  }
  json status(std::int64_t id) const {
    const CliRun r = run("sweep status " + std::to_string(id) + " --db '" + where_ + "' --json");
    EXPECT_EQ(r.status, 0) << r.err;
    return json::parse(r.out);
  }
  // Polls until every task succeeded (or any failed, or the time is up); the last status.
  json wait_finished(std::int64_t id, std::chrono::seconds patience) const {
    const auto until = std::chrono::steady_clock::now() + patience;
    json s;
    do {
      std::this_thread::sleep_for(std::chrono::milliseconds(500));
      s = status(id);
      if (s["finished"].get<bool>() || s["counts"].contains("failed")) break;
    } while (std::chrono::steady_clock::now() < until);
    return s;
  }

  fs::path dir_;
  std::string where_;
};

json planners_sweep(int trials) {
  return {{"name", "planners"},
          {"experiments",
           {{{"experiment", "box-recognition"},
             {"shards", 4},
             {"parameters", {{"trials", trials}, {"seed", 1}, {"world", "model"}}},
             {"grid", {{"planner", {"mi", "pomdp"}}}}}}},
          {"slurm", {{"cpus_per_task", 1}, {"mem_mb", 1024}, {"time_limit", "00:10:00"}}}};
}

// The issue's sweep: box-recognition with MI and the POMDP planner on the model world, 200 trials
// each, 4 shards, as 8 array tasks: each merged experiment is its unsharded run, trial for trial.
TEST_F(SweepOnSlurm, AFourShardSweepOfBothPlannersIsTheUnshardedRunsTrialForTrial) {
  const std::int64_t id = submit(planners_sweep(200));
  const json s = wait_finished(id, std::chrono::seconds(240));
  ASSERT_TRUE(s["finished"].get<bool>()) << s.dump();
  ASSERT_EQ(s["tasks"].size(), 8u);
  ASSERT_EQ(s["experiments"].size(), 2u);
  for (const json& e : s["experiments"]) {
    const std::string planner = e["point"].get<std::string>().substr(std::string("planner=").size());
    aspectlab::testing::expect_the_unsharded_batch(
        where_, e["experiment_id"], "box-recognition --planner " + planner + " --seed 1 --trials 200 --world model",
        200);
  }
}

// One array task killed mid-run (SIGKILL to its process, as a node's OOM killer would): the
// sweep shows it failed; resubmitted alone, the merged experiment is the unsharded batch, with
// no trial place held twice.
TEST_F(SweepOnSlurm, AnArrayTaskKilledMidRunAndResubmittedGivesTheSameResult) {
  constexpr int kTrials = 2000;
  json sweep = planners_sweep(kTrials);
  sweep["experiments"][0]["grid"]["planner"] = {"mi"};
  const std::int64_t id = submit(sweep);
  // Task 1's shard, once it has stored some trials: its runner's pid is in the shard's row.
  std::int64_t runner = 0;
  const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (!runner && std::chrono::steady_clock::now() < until) {
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
    Store store(where_);
    const auto e = store.experiment_by_key("sweep-" + std::to_string(id) + "/0/planner=mi");
    if (!e) continue;
    for (const ShardRecord& sh : store.shards(e->id))
      if (sh.index == 1 && sh.status == RunStatus::Running && sh.trial_count >= 20) {
        Connection c(where_);
        Statement q(c, "SELECT runner_pid FROM experiment_shards WHERE experiment_id = ? AND shard_index = 1");
        q.bind(1, e->id);
        if (q.step()) runner = q.int64(0);
      }
  }
  ASSERT_NE(runner, 0) << "task 1 never ran long enough to be killed mid-run";
  ASSERT_EQ(::kill(pid_t(runner), SIGKILL), 0);
  const json after = wait_finished(id, std::chrono::seconds(180));
  ASSERT_TRUE(after["counts"].contains("failed")) << after.dump();
  EXPECT_EQ(after["tasks"][1]["state"], "failed") << after.dump();

  const CliRun again =
      run("sweep resubmit " + std::to_string(id) + " --db '" + where_ + "' --out " + (dir_ / "out").string());
  ASSERT_EQ(again.status, 0) << again.err;
  EXPECT_NE(again.err.find("again: task(s) 1\n"), std::string::npos) << again.err;
  const json s = wait_finished(id, std::chrono::seconds(180));
  ASSERT_TRUE(s["finished"].get<bool>()) << s.dump();
  EXPECT_EQ(s["jobs"].size(), 2u);  // the array job and the resubmission
  aspectlab::testing::expect_the_unsharded_batch(where_, s["experiments"][0]["experiment_id"],
                                                 "box-recognition --planner mi --seed 1 --trials 2000 --world model",
                                                 kTrials);
}

// Learning as a sweep step: two seeds learn the two-box model as a first array job; the
// experiments' job waits for it (afterok) and each grid point's trials use the model its seed
// stored.
TEST_F(SweepOnSlurm, LearnStepsRunFirstAndTheExperimentsUseTheModelsTheyStored) {
  const json sweep = {{"name", "learned"},
                      {"learn", {{{"scene", "two-boxes"}, {"seeds", {1, 2}}, {"episodes", 20}}}},
                      {"experiments",
                       {{{"experiment", "box-recognition"},
                         {"shards", 2},
                         {"parameters", {{"trials", 10}, {"seed", 1}}},
                         {"grid", {{"model", {"learn:two-boxes/1", "learn:two-boxes/2"}}}}}}}};
  const std::int64_t id = submit(sweep);
  const json s = wait_finished(id, std::chrono::seconds(180));
  ASSERT_TRUE(s["finished"].get<bool>()) << s.dump();
  EXPECT_EQ(s["jobs"].size(), 2u);  // the learn steps' array job, then the experiments'
  ASSERT_EQ(s["models"].size(), 2u);
  Store store(where_);
  for (int k = 0; k < 2; ++k) {
    const json& m = s["models"][std::size_t(k)];
    ASSERT_FALSE(m["model_id"].is_null()) << s.dump();
    const auto model = store.model(m["model_id"]);
    ASSERT_TRUE(model);
    EXPECT_EQ(model->name, "sweep-" + std::to_string(id) + "-two-boxes-s" + std::to_string(k + 1));
    EXPECT_EQ(model->body["provenance"]["seed"], k + 1) << model->body["provenance"].dump();
    const json& e = s["experiments"][std::size_t(k)];
    EXPECT_EQ(e["point"], "model=learn:two-boxes/" + std::to_string(k + 1));
    const auto trials = store.experiment_trials(e["experiment_id"]);
    ASSERT_EQ(trials.size(), 10u);
    for (const TrialRecord& t : trials) EXPECT_EQ(t.model_id, model->id);
  }
}

TEST_F(SweepOnSlurm, RefusesASweepFileThatNamesWhatIsNotThere) {
  const fs::path file = dir_ / "bad.json";
  std::ofstream(file) << R"({"name": "bad", "experiments": [{"experiment": "searchtrack"}]})";
  const CliRun r = run("sweep " + file.string() + " --db '" + where_ + "'");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("experiments[0].experiment"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("does not run in shards"), std::string::npos) << r.err;
  std::ofstream(file) << R"({"name": "bad", "experiments": [{"experiment": "box-recognition",
                             "grid": {"planner": ["mi", "nope"]}}]})";
  const CliRun g = run("sweep " + file.string() + " --db '" + where_ + "'");
  EXPECT_EQ(g.status, 2);
  EXPECT_NE(g.err.find("planner=nope"), std::string::npos) << g.err;
  std::ofstream(file) << R"({"name": "bad", "experiments": [{"experiment": "box-recognition",
                             "parameters": {"model": "learn:two-boxes/3"}}]})";
  const CliRun m = run("sweep " + file.string() + " --db '" + where_ + "'");
  EXPECT_EQ(m.status, 2);
  EXPECT_NE(m.err.find("names no learn step"), std::string::npos) << m.err;
}

}  // namespace
}  // namespace aspectlab::db
