#include "db/store.hpp"

#include <sys/wait.h>
#include <unistd.h>
#include <algorithm>
#include <atomic>
#include <csignal>
#include <filesystem>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "../support/postgres.hpp"
#include "db/migrations.hpp"
#include "db/trial_recorder.hpp"

namespace aspectlab::db {

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// Each test runs on both backends: a fresh SQLite file, and a fresh database of the throwaway
// PostgreSQL cluster (tests/support/postgres.hpp).
class StoreTest : public aspectlab::testing::BackendTest {
 protected:
  NewTrial trial(const std::string& planner = "mi") {
    NewTrial t;
    t.scenario = "two-boxes";
    t.planner = planner;
    t.parameters = {{"seed", 7}};
    t.root_seed = 7;
    t.git_version = "test";
    return t;
  }
};

INSTANTIATE_TEST_SUITE_P(Backends, StoreTest, aspectlab::testing::kBackends, aspectlab::testing::backend_name);

TEST_P(StoreTest, MigratesAnEmptyFileToTheLatestSchema) {
  Store s(where_);
  EXPECT_EQ(s.dialect(), GetParam());
  EXPECT_EQ(s.schema_version(), int(migrations(GetParam()).size()));
  // Opening again applies nothing twice.
  Store again(where_);
  EXPECT_EQ(again.schema_version(), int(migrations(GetParam()).size()));
  if (sqlite()) EXPECT_TRUE(fs::exists(dir_ / "lab.db-wal"));  // WAL journal
}

// One schema version means one schema on either backend.
TEST(StoreMigrations, BothBackendsHaveTheSameVersions) {
  EXPECT_EQ(sqlite_migrations().size(), postgres_migrations().size());
}

TEST_P(StoreTest, RefusesADatabaseFromANewerBuild) {
  { Store s(where_); }
  {
    Connection c(where_);
    Statement(c, "INSERT INTO schema_version (version) VALUES (99)").run();
  }
  EXPECT_THROW(Store s(where_), DbError);
}

// A sim trial's frames: binary JPEGs (zero bytes inside) come back byte for byte, in order,
// with their step, time, tags and scene; another trial has none.
TEST_P(StoreTest, FramesOfATrialComeBackByteForByte) {
  Store s(where_);
  const auto id = s.begin_trial(trial());
  const auto other = s.begin_trial(trial());
  const std::string jpeg("\xff\xd8\x00\x01\xff\xd9", 6);
  std::vector<FrameRecord> frames;
  for (int i = 0; i < 3; ++i)
    frames.push_back({i, i / 2, 0.1 * i, jpeg + char('a' + i), json::array({i}), json::array({{{"id", "table"}}})});
  s.append_frames(id, frames);
  s.append_frames(id, {});  // nothing to write: no error
  const auto back = s.frames(id);
  ASSERT_EQ(back.size(), 3u);
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(back[i].frame_index, i);
    EXPECT_EQ(back[i].step_index, i / 2);
    EXPECT_DOUBLE_EQ(back[i].sim_time_s, 0.1 * i);
    EXPECT_EQ(back[i].jpeg, frames[i].jpeg);
    EXPECT_EQ(back[i].tags, json::array({i}));
    EXPECT_EQ(back[i].scene, frames[i].scene);
  }
  EXPECT_EQ(s.frame_count(id), 3);
  EXPECT_EQ(s.frame_count(other), 0);
  // The same frame twice is refused whole: the batch is one transaction.
  EXPECT_THROW(s.append_frames(id, {frames[2], {9, 2, 1.0, jpeg, json::array(), json::array()}}), DbError);
  EXPECT_EQ(s.frame_count(id), 3);
}

TEST_P(StoreTest, ModelsAreImmutableVersions) {
  Store s(where_);
  const json v1 = {{"a", 1}};
  const auto id1 = s.put_model("boxes", "file:boxes.json", v1);
  EXPECT_EQ(s.put_model("boxes", "file:boxes.json", v1), id1);  // unchanged: same version
  const auto id2 = s.put_model("boxes", "learned:3", {{"a", 2}});
  EXPECT_NE(id1, id2);
  auto m1 = s.model(id1), m2 = s.model(id2);
  ASSERT_TRUE(m1 && m2);
  EXPECT_EQ(m1->version, 1);
  EXPECT_EQ(m2->version, 2);
  EXPECT_EQ(m1->body, v1);
  EXPECT_EQ(s.models().size(), 2u);
  EXPECT_FALSE(s.model(999));
}

// What skills learned is kept by name, every save a version; reopened, the latest is there.
TEST_P(StoreTest, SkillMemoriesKeepEveryVersionAndReadTheLatest) {
  {
    Store s(where_);
    EXPECT_FALSE(s.latest_skill_memory("mallet-skills"));
    s.put_skill_memory("mallet-skills", {{"v", 1}});
    s.put_skill_memory("other", {{"v", 9}});
    s.put_skill_memory("mallet-skills", {{"v", 2}});
  }
  Store s(where_);
  EXPECT_EQ(s.latest_skill_memory("mallet-skills"), json({{"v", 2}}));
  EXPECT_EQ(s.skill_memory_versions("mallet-skills"), 2);
  EXPECT_EQ(s.latest_skill_memory("other"), json({{"v", 9}}));
}

TEST_P(StoreTest, TasksAreNumberedOnceAndRecoveredAfterARestart) {
  std::int64_t running = 0, queued = 0, done = 0;
  {
    Store s(where_);
    const auto add = [&](const char* status) {
      TaskRow t;
      t.kind = "recognize";
      t.request = {{"seed", 1}};
      t.status = status;
      t.created_at = utc_now_iso8601();
      t.id = s.add_task(t);
      s.update_task(t);
      return t.id;
    };
    done = add("SUCCEEDED");
    running = add("RUNNING");
    queued = add("QUEUED");
    EXPECT_LT(done, running);
    EXPECT_LT(running, queued);
    TaskRow t = *s.task(running);
    t.trial_id = 7;
    t.progress = {{"step", 3}};
    t.started_at = utc_now_iso8601();
    s.update_task(t);
    const TaskRow back = *s.task(running);
    EXPECT_EQ(back.trial_id, 7);
    EXPECT_EQ(back.progress["step"], 3);
    EXPECT_TRUE(back.started_at.has_value());
    EXPECT_FALSE(back.ended_at.has_value());
  }
  {
    Connection c(where_);
    Statement(c, "DELETE FROM tasks WHERE id = ?").bind(1, queued).run();  // the newest is gone
  }
  Store s(where_);
  const auto again = [&] {
    TaskRow t;
    t.kind = "recognize";
    t.request = json::object();
    t.status = "QUEUED";
    t.created_at = utc_now_iso8601();
    return s.add_task(t);
  };
  const std::int64_t queued2 = again();
  EXPECT_GT(queued2, queued);  // never the id of a task that is gone
  const std::vector<TaskRow> back = s.recover_tasks({{"code", "interrupted"}});
  ASSERT_EQ(back.size(), 1u);
  EXPECT_EQ(back[0].id, queued2);
  EXPECT_EQ(s.task(running)->status, "FAILED");
  EXPECT_EQ(s.task(running)->error["code"], "interrupted");
  EXPECT_TRUE(s.task(running)->ended_at.has_value());
  EXPECT_EQ(s.task(done)->status, "SUCCEEDED");
  EXPECT_EQ(s.tasks(10).front().id, queued2);  // newest first
}

TEST_P(StoreTest, RecordsATrialWithItsStepsAndResult) {
  Store s(where_);
  const auto id = s.begin_trial(trial());
  s.append_step(id, 0, std::nullopt, {{"index", 0}});
  s.append_step(id, 1, "PULL", {{"index", 1}});
  EXPECT_THROW(s.append_step(id, 1, "PULL", {{"index", 1}}), DbError);         // one row per step
  EXPECT_THROW(s.append_step(999, 0, std::nullopt, json::object()), DbError);  // foreign key
  s.finish_trial(id, RunStatus::Succeeded, std::nullopt, {{"correct", true}});
  const auto t = s.trial(id);
  ASSERT_TRUE(t);
  EXPECT_EQ(t->status, RunStatus::Succeeded);
  EXPECT_EQ(t->step_count, 2);
  EXPECT_EQ(t->root_seed, 7u);
  EXPECT_TRUE(t->result["correct"].get<bool>());
  EXPECT_TRUE(t->ended_at);
  const auto steps = s.steps(id);
  ASSERT_EQ(steps.size(), 2u);
  EXPECT_EQ(steps[1].action, "PULL");
}

TEST_P(StoreTest, PagesAndFiltersTrialsNewestFirst) {
  Store s(where_);
  for (int i = 0; i < 7; ++i) {
    const auto id = s.begin_trial(trial(i % 2 ? "random" : "mi"));
    s.finish_trial(id, RunStatus::Succeeded, std::nullopt, nullptr);
  }
  auto p1 = s.trials({}, 3, std::nullopt);
  ASSERT_EQ(p1.trials.size(), 3u);
  EXPECT_EQ(p1.trials[0].id, 7);
  ASSERT_TRUE(p1.next_page_token);
  auto p2 = s.trials({}, 3, p1.next_page_token);
  auto p3 = s.trials({}, 3, p2.next_page_token);
  EXPECT_EQ(p2.trials[0].id, 4);
  ASSERT_EQ(p3.trials.size(), 1u);
  EXPECT_FALSE(p3.next_page_token);

  TrialFilter f;
  f.planner = "random";
  auto r = s.trials(f, 10, std::nullopt);
  EXPECT_EQ(r.trials.size(), 3u);
  for (const auto& t : r.trials) EXPECT_EQ(t.planner, "random");
  f.status = RunStatus::Failed;
  EXPECT_TRUE(s.trials(f, 10, std::nullopt).trials.empty());
  EXPECT_THROW(s.trials({}, 3, std::string("garbage")), InvalidPageToken);
}

TEST_P(StoreTest, ExperimentsComeBackWithTheirFindingsAndTrialCountsNewestFirst) {
  Store s(where_);
  std::vector<std::int64_t> ids;
  for (int i = 0; i < 5; ++i) {
    ids.push_back(s.begin_experiment(i % 2 ? "box-goal" : "box-recognition", {{"planner", "mi"}, {"trials", i}}));
    for (int k = 0; k < i; ++k) {
      NewTrial t = trial();
      t.experiment_id = ids.back();
      s.finish_trial(s.begin_trial(t), RunStatus::Succeeded, std::nullopt, nullptr);
    }
  }
  s.finish_experiment(ids[4], RunStatus::Succeeded, {{"accuracy", 0.75}});
  const auto e = s.experiment(ids[4]);
  ASSERT_TRUE(e);
  EXPECT_EQ(e->name, "box-recognition");
  EXPECT_EQ(e->status, RunStatus::Succeeded);
  EXPECT_EQ(e->summary["accuracy"], 0.75);
  EXPECT_EQ(e->parameters["trials"], 4);
  EXPECT_EQ(e->trial_count, 4);
  EXPECT_TRUE(e->ended_at);
  EXPECT_TRUE(s.experiment(ids[3])->summary.is_null());  // still running: no findings yet
  EXPECT_FALSE(s.experiment(999));

  const auto p1 = s.experiments(std::nullopt, 2, std::nullopt);
  ASSERT_EQ(p1.experiments.size(), 2u);
  EXPECT_EQ(p1.experiments[0].id, ids[4]);
  ASSERT_TRUE(p1.next_page_token);
  const auto p2 = s.experiments(std::nullopt, 2, p1.next_page_token);
  const auto p3 = s.experiments(std::nullopt, 2, p2.next_page_token);
  EXPECT_EQ(p2.experiments[0].id, ids[2]);
  ASSERT_EQ(p3.experiments.size(), 1u);
  EXPECT_FALSE(p3.next_page_token);
  const auto named = s.experiments(std::string("box-goal"), 10, std::nullopt);
  ASSERT_EQ(named.experiments.size(), 2u);
  for (const auto& x : named.experiments) EXPECT_EQ(x.name, "box-goal");
  // A token is good only for the listing that gave it: not another filter's, nor the trials'.
  const auto g1 = s.experiments(std::string("box-recognition"), 1, std::nullopt);
  EXPECT_THROW(s.experiments(std::nullopt, 1, g1.next_page_token), InvalidPageToken);
  EXPECT_THROW(s.trials({}, 1, p1.next_page_token), InvalidPageToken);
}

TEST_P(StoreTest, RefusesASeedThatDoesNotFitAnSqliteInteger) {
  Store s(where_);
  NewTrial t = trial();
  t.root_seed = ~0ULL;
  EXPECT_THROW(s.begin_trial(t), std::invalid_argument);
}

// A real process writes steps and is killed with SIGKILL mid-trial: what it committed is
// there, nothing is corrupt, and the trial reads FAILED (interrupted) once reopened.
TEST_P(StoreTest, ATrialOfAKilledProcessIsMarkedInterruptedAndKeepsItsSteps) {
  { Store s(where_); }
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    Store s(where_);
    const auto id = s.begin_trial(trial());
    for (int i = 0; i < 3; ++i) s.append_step(id, i, std::nullopt, {{"index", i}});
    ::raise(SIGKILL);  // no destructor, no rollback, no clean close
    _exit(0);
  }
  int status = 0;
  waitpid(child, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status));
  ASSERT_EQ(WTERMSIG(status), SIGKILL);

  Store s(where_);
  EXPECT_EQ(s.interrupted_at_open(), 1);
  const auto t = s.trial(1);
  ASSERT_TRUE(t);
  EXPECT_EQ(t->status, RunStatus::Failed);
  EXPECT_EQ(t->status_detail, "interrupted");
  EXPECT_EQ(s.steps(1).size(), 3u);
  if (!sqlite()) return;
  Connection c(where_);
  Statement q(c, "PRAGMA integrity_check");
  ASSERT_TRUE(q.step());
  EXPECT_EQ(q.text(0), "ok");
}

TEST_P(StoreTest, ATrialOfALiveProcessIsLeftRunningUntilThatProcessDies) {
  { Store s(where_); }
  int ready[2];
  ASSERT_EQ(pipe(ready), 0);
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    Store s(where_);
    s.begin_trial(trial());
    (void)!write(ready[1], "x", 1);
    for (;;) pause();  // a long trial
  }
  char c;
  ASSERT_EQ(read(ready[0], &c, 1), 1);
  {
    Store s(where_);
    EXPECT_EQ(s.interrupted_at_open(), 0);
    EXPECT_EQ(s.trial(1)->status, RunStatus::Running);
  }
  kill(child, SIGKILL);
  waitpid(child, nullptr, 0);
  Store s(where_);
  EXPECT_EQ(s.trial(1)->status, RunStatus::Failed);
  close(ready[0]);
  close(ready[1]);
}

// A runner is a process, not a pid: a container restarted after kill -9 runs its server as PID
// 1 again, and the trial the old PID 1 left must not look alive to the new one.
TEST_P(StoreTest, ATrialWhoseRunnerHadThisPidButStartedAtAnotherTimeIsInterrupted) {
  {
    Store s(where_);
    s.begin_trial(trial());
    Connection c(where_);
    Statement q(c, "SELECT runner FROM trials WHERE id = 1");
    ASSERT_TRUE(q.step());
    const std::string runner = q.text(0);  // boot:pid:start of this very process
    ASSERT_EQ(std::count(runner.begin(), runner.end(), ':'), 2) << runner;
    EXPECT_NE(runner.find(":" + std::to_string(getpid()) + ":"), std::string::npos) << runner;
    const std::string other_start = runner.substr(0, runner.rfind(':') + 1) + "1";
    Statement(c, "UPDATE trials SET runner = ? WHERE id = 1").bind(1, other_start).run();
  }
  Store s(where_);
  EXPECT_EQ(s.interrupted_at_open(), 1);
  EXPECT_EQ(s.trial(1)->status_detail, "interrupted");
}

// A server that keeps its store open still sees a CLI experiment's trial end when that process
// is killed: mark_dead_runners finds it without the store being opened again.
TEST_P(StoreTest, AnOpenStoreFindsATrialWhoseRunnerDied) {
  Store s(where_);
  int ready[2];
  ASSERT_EQ(pipe(ready), 0);
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    Store mine(where_);
    mine.begin_trial(trial());
    (void)!write(ready[1], "x", 1);
    for (;;) pause();
  }
  char c;
  ASSERT_EQ(read(ready[0], &c, 1), 1);
  EXPECT_EQ(s.mark_dead_runners(), 0);  // alive
  EXPECT_EQ(s.trial(1)->status, RunStatus::Running);
  kill(child, SIGKILL);
  waitpid(child, nullptr, 0);
  EXPECT_EQ(s.mark_dead_runners(), 1);
  EXPECT_EQ(s.trial(1)->status, RunStatus::Failed);
  EXPECT_EQ(s.trial(1)->status_detail, "interrupted");
  close(ready[0]);
  close(ready[1]);
}

// Shards join one experiment by its key; a shard that succeeded is not run again; a failed one
// loses its trials when claimed again; the summaries come back once every shard succeeded.
TEST_P(StoreTest, ShardsJoinOneExperimentAndEachPlaceHoldsOneTrial) {
  Store s(where_);
  const json params = {{"trials", 4}, {"seed", 1}};
  const auto id = s.join_experiment("sweep-1/box", "box-recognition", params);
  EXPECT_EQ(s.join_experiment("sweep-1/box", "box-recognition", params), id);
  EXPECT_THROW(s.join_experiment("sweep-1/box", "box-recognition", {{"trials", 5}}), DbError);
  EXPECT_THROW(s.join_experiment("sweep-1/box", "box-goal", params), DbError);
  const auto run_shard = [&](int index, int count) {
    for (int k = index; k < 4; k += count) {
      NewTrial t = trial();
      t.experiment_id = id;
      t.trial_index = k;
      s.finish_trial(s.begin_trial(t), RunStatus::Succeeded, std::nullopt, {{"k", k}});
    }
  };
  ASSERT_EQ(s.claim_shard(id, 0, 2), Store::ShardClaim::Claimed);
  run_shard(0, 2);
  EXPECT_FALSE(s.finish_shard(id, 0, RunStatus::Succeeded, std::nullopt, {{"shard", 0}}));  // shard 1 missing
  EXPECT_EQ(s.claim_shard(id, 0, 2), Store::ShardClaim::AlreadyDone);
  EXPECT_THROW(s.claim_shard(id, 1, 3), DbError);  // another split
  EXPECT_THROW(s.claim_shard(id, 2, 2), std::invalid_argument);
  ASSERT_EQ(s.claim_shard(id, 1, 2), Store::ShardClaim::Claimed);
  {  // a place holds one trial
    NewTrial t = trial();
    t.experiment_id = id;
    t.trial_index = 0;
    EXPECT_THROW(s.begin_trial(t), DbError);
  }
  run_shard(1, 2);
  EXPECT_FALSE(s.finish_shard(id, 1, RunStatus::Failed, "killed", nullptr));
  EXPECT_EQ(s.experiment(id)->status, RunStatus::Failed);
  EXPECT_EQ(s.experiment(id)->trial_count, 4);
  ASSERT_EQ(s.claim_shard(id, 1, 2), Store::ShardClaim::Claimed);  // again: its trials go
  EXPECT_EQ(s.experiment(id)->trial_count, 2);
  EXPECT_EQ(s.experiment(id)->status, RunStatus::Running);
  run_shard(1, 2);
  const auto all = s.finish_shard(id, 1, RunStatus::Succeeded, std::nullopt, {{"shard", 1}});
  ASSERT_TRUE(all);
  EXPECT_EQ(*all, (std::vector<json>{{{"shard", 0}}, {{"shard", 1}}}));
  const auto shards = s.shards(id);
  ASSERT_EQ(shards.size(), 2u);
  EXPECT_EQ(shards[1].status, RunStatus::Succeeded);
  EXPECT_EQ(shards[1].trial_count, 2);
  const auto trials = s.experiment_trials(id);
  ASSERT_EQ(trials.size(), 4u);
  for (int k = 0; k < 4; ++k) {
    EXPECT_EQ(trials[std::size_t(k)].trial_index, k);
    EXPECT_EQ(trials[std::size_t(k)].result["k"], k);
  }
  EXPECT_EQ(s.experiment(id)->key, "sweep-1/box");
}

// A shard whose process was killed reads FAILED (interrupted) once the store looks, and can be
// claimed again; until then it is running, and a second claim is refused.
TEST_P(StoreTest, AShardOfAKilledProcessIsInterruptedAndClaimedAgain) {
  std::int64_t id = 0;
  {
    Store s(where_);
    id = s.join_experiment("k", "box-recognition", json::object());
  }
  int ready[2];
  ASSERT_EQ(pipe(ready), 0);
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    Store mine(where_);
    mine.claim_shard(id, 0, 1);
    (void)!write(ready[1], "x", 1);
    for (;;) pause();
  }
  char c;
  ASSERT_EQ(read(ready[0], &c, 1), 1);
  Store s(where_);
  EXPECT_THROW(s.claim_shard(id, 0, 1), DbError);  // its runner lives
  kill(child, SIGKILL);
  waitpid(child, nullptr, 0);
  s.mark_dead_runners();
  ASSERT_EQ(s.shards(id).size(), 1u);
  EXPECT_EQ(s.shards(id)[0].status, RunStatus::Failed);
  EXPECT_EQ(s.shards(id)[0].detail, "interrupted");
  EXPECT_EQ(s.experiment(id)->status, RunStatus::Running);  // a sharded experiment waits for its shards
  EXPECT_EQ(s.claim_shard(id, 0, 1), Store::ShardClaim::Claimed);
  close(ready[0]);
  close(ready[1]);
}

// Four processes write at once: each puts model versions and trials with their steps. Every
// version number is given once, and every trial has all its steps.
TEST_P(StoreTest, ConcurrentWritersGiveEachVersionOnceAndKeepEveryTrialWhole) {
  { Store s(where_); }
  std::vector<pid_t> children;
  for (int w = 0; w < 4; ++w) {
    const pid_t child = fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
      int code = 0;
      try {
        Store mine(where_);
        for (int i = 0; i < 10; ++i) {
          mine.put_model("shared", "test", {{"writer", w}, {"i", i}});
          NewTrial t = trial();
          const auto id = mine.begin_trial(t);
          for (int k = 0; k < 5; ++k) mine.append_step(id, k, std::nullopt, {{"k", k}});
          mine.finish_trial(id, RunStatus::Succeeded, std::nullopt, {{"writer", w}});
        }
      } catch (const std::exception& e) {
        std::fprintf(stderr, "writer %d: %s\n", w, e.what());
        code = 1;
      }
      _exit(code);
    }
    children.push_back(child);
  }
  for (pid_t child : children) {
    int status = 0;
    waitpid(child, &status, 0);
    EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
  }
  Store s(where_);
  const auto models = s.models();
  ASSERT_EQ(models.size(), 40u);
  for (std::size_t i = 0; i < models.size(); ++i) EXPECT_EQ(models[i].version, int(i) + 1);
  const auto page = s.trials({}, 100, std::nullopt);
  ASSERT_EQ(page.trials.size(), 40u);
  for (const TrialRecord& t : page.trials) {
    EXPECT_EQ(t.status, RunStatus::Succeeded);
    EXPECT_EQ(t.step_count, 5);
  }
}

TEST_P(StoreTest, ARecorderThatIsNotFinishedMarksItsTrialFailed) {
  Store s(where_);
  std::int64_t id;
  {
    ObjectModel m;
    TrialRecorder r(s, m, trial());
    id = r.trial_id();
  }
  EXPECT_EQ(s.trial(id)->status, RunStatus::Failed);
  EXPECT_EQ(s.trial(id)->status_detail, "aborted before the episode ended");
}

}  // namespace
}  // namespace aspectlab::db

namespace aspectlab::db {
namespace {

// Reads take read connections of their own: readers on four threads while a writer appends
// trials all succeed, never see a trial half written, and see every trial once it is finished.
TEST(StoreReaders, ReadersOnSeveralThreadsRunBesideAWriter) {
  const fs::path dir = fs::temp_directory_path() / ("aspectlab-store-readers-" + std::to_string(getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  {
    Store store(dir / "lab.db");
    std::atomic<bool> done{false};
    std::atomic<int> reads{0}, bad{0};
    std::vector<std::thread> readers;
    for (int r = 0; r < 4; ++r)
      readers.emplace_back([&] {
        while (!done) {
          const TrialPage page = store.trials({}, 20, std::nullopt);
          for (const TrialRecord& t : page.trials)
            if (t.status == RunStatus::Succeeded && t.result["n"] != t.id) ++bad;
          ++reads;
        }
      });
    for (int i = 0; i < 200; ++i) {
      NewTrial t;
      t.scenario = "two-boxes";
      t.planner = "mi";
      const std::int64_t id = store.begin_trial(t);
      store.append_step(id, 0, std::string("PULL"), {{"i", i}});
      store.finish_trial(id, RunStatus::Succeeded, std::nullopt, {{"n", id}});
    }
    done = true;
    for (auto& t : readers) t.join();
    EXPECT_EQ(bad, 0);
    EXPECT_GT(reads, 4);
    const TrialPage last = store.trials({}, 1, std::nullopt);
    ASSERT_EQ(last.trials.size(), 1u);
    EXPECT_EQ(last.trials[0].result["n"], last.trials[0].id);
    EXPECT_EQ(store.steps(last.trials[0].id).size(), 1u);
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace aspectlab::db
