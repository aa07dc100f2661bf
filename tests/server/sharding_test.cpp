// Experiments in shards, run as a sweep runs them: several aspectlab processes at once, each
// `experiment box-recognition --shard I/N` into one store (an SQLite file, or a database of the
// throwaway PostgreSQL cluster), merged by `experiment results`, against one unsharded run.
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <deque>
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

class Sharding : public aspectlab::testing::BackendTest {
 protected:
  // `aspectlab ARGS --db WHERE` started in the background, its stdout thrown away and its stderr
  // kept in dir_ (stderr_of), so that a shard that fails says why.
  pid_t start(const std::vector<std::string>& args) const {
    std::vector<std::string> argv = {ASPECTLAB_BINARY};
    argv.insert(argv.end(), args.begin(), args.end());
    argv.insert(argv.end(), {"--db", where_});
    const pid_t pid = fork();
    if (pid == 0) {
      std::freopen("/dev/null", "w", stdout);
      std::freopen((dir_ / ("stderr-" + std::to_string(getpid()))).c_str(), "w", stderr);
      std::vector<char*> c;
      for (auto& a : argv) c.push_back(a.data());
      c.push_back(nullptr);
      execv(c[0], c.data());
      _exit(127);
    }
    return pid;
  }
  static int exit_status(pid_t pid) {
    int status = 0;
    waitpid(pid, &status, 0);
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }
  // The last lines a shard wrote to stderr.
  std::string stderr_of(pid_t pid) const {
    std::ifstream in(dir_ / ("stderr-" + std::to_string(pid)));
    std::deque<std::string> tail;
    for (std::string line; std::getline(in, line);) {
      tail.push_back(line);
      if (tail.size() > 30) tail.pop_front();
    }
    std::string text;
    for (const auto& line : tail) text += line + "\n";
    return text;
  }
  std::string stderr_of(const std::vector<pid_t>& pids) const {
    std::string text;
    for (const pid_t p : pids) text += "shard " + std::to_string(p) + " wrote:\n" + stderr_of(p);
    return text;
  }
  // Waits for each shard and expects it to have exited 0; a failure shows its stderr.
  void expect_succeeded(const std::vector<pid_t>& pids) const {
    for (const pid_t p : pids) {
      const int status = exit_status(p);
      EXPECT_EQ(status, 0) << "shard " << p << " wrote:\n" << stderr_of(p);
    }
  }
  std::vector<std::string> shard(int trials, const std::string& key, int index, int count) const {
    return {"experiment",       "box-recognition",
            "--planner",        "mi",
            "--trials",         std::to_string(trials),
            "--seed",           "1",
            "--experiment-key", key,
            "--shard",          std::to_string(index) + "/" + std::to_string(count)};
  }
  json results(std::int64_t id) const { return aspectlab::testing::experiment_results(where_, id); }
  std::int64_t experiment_of(const std::string& key) const {
    Store s(where_);
    const auto e = s.experiment_by_key(key);
    return e ? e->id : 0;
  }
  void expect_the_unsharded_batch(std::int64_t merged, int trials) const {
    aspectlab::testing::expect_the_unsharded_batch(
        where_, merged, "box-recognition --planner mi --seed 1 --trials " + std::to_string(trials), trials);
  }
};

INSTANTIATE_TEST_SUITE_P(Backends, Sharding, aspectlab::testing::kBackends, aspectlab::testing::backend_name);

TEST_P(Sharding, FourShardsAtOnceAreTheUnshardedBatchTrialForTrial) {
  std::vector<pid_t> shards;
  for (int i = 0; i < 4; ++i) shards.push_back(start(shard(200, "four", i, 4)));
  expect_succeeded(shards);
  SCOPED_TRACE(stderr_of(shards));  // what the shards said, should their merge differ
  const std::int64_t id = experiment_of("four");
  ASSERT_NE(id, 0);
  expect_the_unsharded_batch(id, 200);
  // Again: a shard that succeeded runs nothing and adds no trial.
  const CliRun again =
      run("experiment box-recognition --planner mi --trials 200 --seed 1 --experiment-key four "
          "--shard 2/4 --db '" +
          where_ + "'");
  EXPECT_EQ(again.status, 0) << again.err;
  EXPECT_NE(again.err.find("has succeeded already"), std::string::npos) << again.err;
  EXPECT_EQ(results(id)["trials"], 200);  // the merged experiment's trials, none added
}

// A shard killed with SIGKILL mid-run reads failed (interrupted) with its partial trials; run
// again, it replaces them, and the whole is the unsharded batch with no place held twice.
TEST_P(Sharding, AShardKilledMidRunAndRunAgainGivesTheSameBatch) {
  constexpr int kTrials = 800;
  const pid_t doomed = start(shard(kTrials, "killed", 1, 4));
  std::int64_t id = 0, stored = 0;
  for (int i = 0; i < 4000 && stored < 20; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
    if (!id) id = experiment_of("killed");
    if (id) {
      Store s(where_);
      stored = s.experiment(id)->trial_count;
    }
  }
  ASSERT_GE(stored, 20) << "the shard stored too few trials to be killed mid-run";
  kill(doomed, SIGKILL);
  waitpid(doomed, nullptr, 0);
  const json after_kill = results(id);
  ASSERT_EQ(after_kill["shards"]["failed"].size(), 1u) << after_kill.dump();
  EXPECT_EQ(after_kill["shards"]["failed"][0]["index"], 1);
  EXPECT_EQ(after_kill["shards"]["failed"][0]["detail"], "interrupted");
  EXPECT_EQ(after_kill["shards"]["missing"], json::array({0, 2, 3}));
  EXPECT_LT(after_kill["trials"].get<int>(), kTrials / 4);  // killed before its end

  std::vector<pid_t> rest;
  for (int i : {0, 1, 2, 3}) rest.push_back(start(shard(kTrials, "killed", i, 4)));
  expect_succeeded(rest);
  expect_the_unsharded_batch(id, kTrials);
}

// A goal batch (Sec. 5.2.1's box-goal, the POMDP planner) shards the same way.
TEST_P(Sharding, ThreeShardsOfAGoalBatchAreTheUnshardedBatch) {
  std::vector<pid_t> shards;
  for (int i = 0; i < 3; ++i)
    shards.push_back(start({"experiment", "box-goal", "--planner", "pomdp", "--trials", "30", "--seed", "2",
                            "--experiment-key", "goal", "--shard", std::to_string(i) + "/3"}));
  expect_succeeded(shards);
  const std::int64_t id = experiment_of("goal");
  ASSERT_NE(id, 0);
  // Its default presents far and near: trial i in the (i mod 2)-th region, shards or not.
  aspectlab::testing::expect_the_unsharded_batch(where_, id, "box-goal --planner pomdp --trials 30 --seed 2", 30);
}

// Chapter 3's goal batches in the sim world (Dexter planning on the mallet's ATG) shard too: the
// runs of the merge, in the order of their places, are the unsharded batch's.
TEST_P(Sharding, TwoShardsOfAGraspAndPlaceBatchAreTheUnshardedBatch) {
  std::vector<pid_t> shards;
  for (int i = 0; i < 2; ++i)
    shards.push_back(start({"experiment", "grasp-and-place", "--trials", "6", "--seed", "3", "--experiment-key",
                            "place", "--shard", std::to_string(i) + "/2"}));
  expect_succeeded(shards);
  const std::int64_t id = experiment_of("place");
  ASSERT_NE(id, 0);
  aspectlab::testing::expect_the_unsharded_batch(where_, id, "grasp-and-place --trials 6 --seed 3", 6);
  const json runs = results(id)["findings"]["runs"];
  ASSERT_EQ(runs.size(), 6u);
  for (int k = 0; k < 6; ++k) EXPECT_EQ(runs[std::size_t(k)]["trial"], k);
}

TEST_P(Sharding, RefusesAShardThatDoesNotExistAndAnExperimentThatDoesNotShard) {
  const std::string db = " --db '" + where_ + "'";
  const CliRun bad = run("experiment box-recognition --trials 4 --shard 4/4" + db);
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.err.find("I must be in [0, N)"), std::string::npos) << bad.err;
  const CliRun words = run("experiment box-recognition --trials 4 --shard one/4" + db);
  EXPECT_EQ(words.status, 2);
  EXPECT_NE(words.err.find("is not I/N"), std::string::npos) << words.err;
  const CliRun no_store = run("experiment box-recognition --trials 4 --shard 0/2");
  EXPECT_EQ(no_store.status, 2);
  EXPECT_NE(no_store.err.find("needs --db"), std::string::npos) << no_store.err;
  const CliRun other_split = run("experiment box-recognition --trials 4 --experiment-key k --shard 0/2" + db);
  ASSERT_EQ(other_split.status, 0) << other_split.err;
  const CliRun resplit = run("experiment box-recognition --trials 4 --experiment-key k --shard 1/3" + db);
  EXPECT_EQ(resplit.status, 1);
  EXPECT_NE(resplit.err.find("is split into 2 shards, not 3"), std::string::npos) << resplit.err;
  const CliRun changed = run("experiment box-recognition --trials 5 --experiment-key k --shard 1/2" + db);
  EXPECT_EQ(changed.status, 1);
  EXPECT_NE(changed.err.find("with other parameters"), std::string::npos) << changed.err;
  const CliRun searchtrack = run("experiment searchtrack --shard 0/2" + db);
  EXPECT_NE(searchtrack.status, 0);  // a learning run is one sequence: it has no --shard
}

}  // namespace
}  // namespace aspectlab::db
