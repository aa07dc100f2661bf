// The fork-join team (core/util/team.hpp): every member runs every job once, the caller sees
// what the members wrote, an exception comes back to the caller, and a team that fell asleep
// between jobs wakes for the next; for_each hands every item out once, more of them to the
// member that is free, and what follows (or goes before) the items runs once on each member
// after (before) its own.
// Also in solver_threads_tests, run under ThreadSanitizer.
#include "core/util/team.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <stdexcept>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

namespace aspectlab {
namespace {

TEST(Team, EveryMemberRunsEveryJobOnceAndTheCallerSeesWhatTheyWrote) {
  for (const int size : {1, 2, 3}) {
    SCOPED_TRACE(size);
    Team team(size);
    std::vector<long> sums(std::size_t(size), 0);  // each member writes its own slot only
    for (int job = 0; job < 20'000; ++job) {
      std::vector<int> ran(std::size_t(size), 0);
      team.run([&](int k) {
        ++ran[std::size_t(k)];
        sums[std::size_t(k)] += job;
      });
      for (int k = 0; k < size; ++k) ASSERT_EQ(ran[std::size_t(k)], 1) << "job " << job << ", member " << k;
    }
    for (int k = 0; k < size; ++k) EXPECT_EQ(sums[std::size_t(k)], 20'000L * 19'999 / 2);
  }
}

TEST(Team, TheCallerIsMemberZero) {
  Team team(2);
  std::thread::id at_zero, at_one;
  team.run([&](int k) { (k == 0 ? at_zero : at_one) = std::this_thread::get_id(); });
  EXPECT_EQ(at_zero, std::this_thread::get_id());
  EXPECT_NE(at_one, std::this_thread::get_id());
}

TEST(Team, AMembersExceptionReachesTheCallerAndTheTeamGoesOn) {
  Team team(2);
  EXPECT_THROW(team.run([](int k) {
    if (k == 1) throw std::runtime_error("member 1 failed");
  }),
               std::runtime_error);
  int ran = 0;
  team.run([&](int k) {
    if (k == 0) ++ran;
  });
  EXPECT_EQ(ran, 1);
}

TEST(Team, AHelperAsleepBetweenJobsWakesForTheNext) {
  Team team(2);
  for (int round = 0; round < 3; ++round) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));  // long past the spinning
    int helper_ran = 0;
    team.run([&](int k) {
      if (k == 1) ++helper_ran;
    });
    EXPECT_EQ(helper_ran, 1) << "round " << round;
  }
}

TEST(Team, ForEachRunsEveryItemOnceWhateverTheGrain) {
  for (const int size : {1, 2, 3})
    for (const std::size_t grain : {std::size_t{0}, std::size_t{1}, std::size_t{7}, std::size_t{1000}}) {
      SCOPED_TRACE(testing::Message() << size << " members, grain " << grain);
      Team team(size);
      for (const std::size_t count : {std::size_t{0}, std::size_t{1}, std::size_t{13}, std::size_t{5000}}) {
        std::vector<int> ran(count, 0), by(count, -1);
        team.for_each(count, grain, [&](int k, std::size_t i) {
          ++ran[i];  // each item is one member's alone
          by[i] = k;
        });
        for (std::size_t i = 0; i < count; ++i) {
          ASSERT_EQ(ran[i], 1) << "item " << i << " of " << count;
          ASSERT_GE(by[i], 0);
          ASSERT_LT(by[i], size);
        }
      }
    }
}

TEST(Team, ForEachGivesMoreItemsToTheMemberThatIsFree) {
  // Member 1 is slow on every item it takes: member 0 takes most of them.
  Team team(2);
  std::vector<int> by(64, -1);
  team.for_each(by.size(), 1, [&](int k, std::size_t i) {
    by[i] = k;
    if (k == 1) std::this_thread::sleep_for(std::chrono::milliseconds(20));
  });
  const auto taken_by_zero = std::count(by.begin(), by.end(), 0);
  EXPECT_GT(taken_by_zero, 48) << "a static split would give each member 32";
}

TEST(Team, ForEachThenRunsOnceOnEachMemberAfterItsItems) {
  for (const int size : {1, 2, 3})
    for (const std::size_t count : {std::size_t{0}, std::size_t{1}, std::size_t{40}}) {
      SCOPED_TRACE(testing::Message() << size << " members, " << count << " items");
      Team team(size);
      std::vector<int> thens(std::size_t(size), 0);
      std::vector<std::size_t> taken(std::size_t(size), 0), taken_before_then(std::size_t(size), 0);
      std::atomic<std::size_t> items_done{0};
      std::vector<std::size_t> seen_by_then(std::size_t(size), 0);
      team.for_each(
          count, 1,
          [&](int k, std::size_t) {
            ++taken[std::size_t(k)];
            items_done.fetch_add(1);
          },
          [&](int k) {
            ++thens[std::size_t(k)];
            taken_before_then[std::size_t(k)] = taken[std::size_t(k)];
            seen_by_then[std::size_t(k)] = items_done.load();
          });
      // With more than one item to share, every member continues; otherwise the caller alone.
      const int continuing = count > 1 ? size : 1;
      for (int k = 0; k < size; ++k) EXPECT_EQ(thens[std::size_t(k)], k < continuing ? 1 : 0) << "member " << k;
      std::size_t total = 0;
      for (int k = 0; k < size; ++k) {
        EXPECT_EQ(taken_before_then[std::size_t(k)], taken[std::size_t(k)]) << "member " << k << " took an item after";
        total += taken[std::size_t(k)];
      }
      EXPECT_EQ(total, count);
      // A member continues once no item is left to take; the last ones taken may still be under way.
      for (int k = 0; k < continuing; ++k) EXPECT_GE(seen_by_then[std::size_t(k)] + std::size_t(size), count);
    }
}

TEST(Team, ForEachAfterRunsFirstOnceOnEachMemberBeforeItsItems) {
  for (const int size : {1, 2, 3})
    for (const std::size_t count : {std::size_t{0}, std::size_t{1}, std::size_t{40}}) {
      SCOPED_TRACE(testing::Message() << size << " members, " << count << " items");
      Team team(size);
      std::vector<int> firsts(std::size_t(size), 0);
      std::vector<std::size_t> taken(std::size_t(size), 0), taken_before_first(std::size_t(size), 0);
      team.for_each_after(
          [&](int k) {
            ++firsts[std::size_t(k)];
            taken_before_first[std::size_t(k)] = taken[std::size_t(k)];
          },
          count, 1, [&](int k, std::size_t) { ++taken[std::size_t(k)]; });
      const int sharing = count > 1 ? size : 1;
      std::size_t total = 0;
      for (int k = 0; k < size; ++k) {
        EXPECT_EQ(firsts[std::size_t(k)], k < sharing ? 1 : 0) << "member " << k;
        EXPECT_EQ(taken_before_first[std::size_t(k)], 0u) << "member " << k << " took an item before";
        total += taken[std::size_t(k)];
      }
      EXPECT_EQ(total, count);
    }
}

TEST(Team, NoMembersIsAnError) { EXPECT_THROW(Team(0), std::invalid_argument); }

}  // namespace
}  // namespace aspectlab
