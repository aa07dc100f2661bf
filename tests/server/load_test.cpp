// What a loaded machine must not change. These tests load every core themselves, so ctest runs
// them alone (RUN_SERIAL): they would otherwise be the load under which other tests are timed.
#include <atomic>
#include <thread>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "../support/cli_run.hpp"

namespace {

using nlohmann::json;

// Another job keeping every core busy while it lives (as `stress --cpu N`).
class CpuLoad {
 public:
  explicit CpuLoad(unsigned threads) {
    for (unsigned i = 0; i < threads; ++i)
      busy_.emplace_back([this] {
        volatile std::uint64_t x = 0;
        while (!stop_.load(std::memory_order_relaxed)) x = x + 1;
      });
  }
  ~CpuLoad() {
    stop_ = true;
    for (auto& t : busy_) t.join();
  }

 private:
  std::atomic<bool> stop_{false};
  std::vector<std::thread> busy_;
};

// Work budgets, not wall-clock, decide what a seed gives: the same --json bytes on an idle
// machine and on one whose cores another job keeps busy, policy solves included.
TEST(Cli, APomdpExperimentGivesTheSameJsonOnALoadedMachine) {
  // box-goal presents far and near: two policy solves, one per region.
  for (const std::string args : {"experiment box-goal --planner pomdp --trials 20 --seed 3 --json",
                                 "experiment box-recognition --planner pomdp --trials 20 --seed 3 --json"}) {
    SCOPED_TRACE(args);
    const CliRun quiet = run(args);
    ASSERT_EQ(quiet.status, 0) << quiet.err;
    CliRun loaded;
    {
      CpuLoad load(std::max(2u, std::thread::hardware_concurrency()));
      loaded = run(args);
    }
    ASSERT_EQ(loaded.status, 0) << loaded.err;
    EXPECT_EQ(quiet.out, loaded.out);
  }
}

}  // namespace
