#include "server/send_queue.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace aspectlab::server {
namespace {

OutFrame frame(std::uint32_t channel, bool droppable, std::size_t bytes = 10) {
  return {std::string(bytes, 'x'), nullptr, true, droppable, channel};
}

// Within the limits nothing is dropped, however many beliefs queue up: a client that reads
// as fast as it can loses no step even when a task publishes faster than one write.
TEST(SendQueue, AClientThatKeepsUpLosesNoBelief) {
  SendQueue q(100, 1 << 20);
  for (int i = 0; i < 50; ++i) EXPECT_EQ(q.push(frame(2, true), i > 0), 0u);
  EXPECT_EQ(q.size(), 50u);
}

TEST(SendQueue, UnderBackpressureAStaleBeliefGoesFirst) {
  SendQueue q(3, 1 << 20);
  EXPECT_EQ(q.push(frame(2, true), false), 0u);
  EXPECT_EQ(q.push(frame(3, false), false), 0u);
  EXPECT_EQ(q.push(frame(2, true), false), 0u);  // stale now, but within the limits: kept
  EXPECT_EQ(q.push(frame(4, true), false), 1u);  // over by one: the stale /belief goes
  std::vector<std::uint32_t> channels;
  while (!q.empty()) {
    channels.push_back(q.front().channel);
    q.pop_front();
  }
  EXPECT_EQ(channels, (std::vector<std::uint32_t>{3, 2, 4}));
}

// Two trials running at once: each one's newest belief stays queued; neither replaces the other's.
TEST(SendQueue, ABeliefReplacesOnlyTheStaleOneOfItsOwnTask) {
  SendQueue q(2, 1 << 20);
  OutFrame a = frame(2, true), b = frame(2, true);
  a.stream = 7;
  b.stream = 8;
  EXPECT_EQ(q.push(a, false), 0u);
  EXPECT_EQ(q.push(b, false), 0u);
  EXPECT_EQ(q.push(a, false), 1u);  // over: task 7's stale belief goes, task 8's newest stays
  ASSERT_EQ(q.size(), 2u);
  EXPECT_EQ(q.front().stream, 8);
}

TEST(SendQueue, TheFrameInFlightIsNeverDropped) {
  SendQueue q(1, 1 << 20);
  q.push(frame(2, true), false);
  EXPECT_EQ(q.push(frame(2, true), true), 0u);  // over, but the front is being written
  EXPECT_EQ(q.size(), 2u);
}

TEST(SendQueue, StaysWithinItsLimitsWhateverIsPushed) {
  SendQueue q(8, 1000);
  std::size_t dropped = 0;
  for (int i = 0; i < 1000; ++i) {
    dropped += q.push(frame(std::uint32_t(1 + i % 3), i % 3 == 0, 50), i > 0);
    ASSERT_LE(q.size(), 9u);  // the limit, plus the frame in flight
    ASSERT_LE(q.bytes(), 1000u + 50u);
  }
  EXPECT_GT(dropped, 900u);
  EXPECT_EQ(q.size() + dropped, 1000u);
}

TEST(SendQueue, DropsDroppableFramesBeforeOthers) {
  SendQueue q(3, 1 << 20);
  q.push(frame(5, false), false);
  q.push(frame(2, true), false);
  q.push(frame(6, false), false);
  q.push(frame(7, false), false);  // over by one: the /belief goes first
  ASSERT_EQ(q.size(), 3u);
  std::vector<std::uint32_t> channels;
  while (!q.empty()) {
    channels.push_back(q.front().channel);
    q.pop_front();
  }
  EXPECT_EQ(channels, (std::vector<std::uint32_t>{5, 6, 7}));
  EXPECT_EQ(q.bytes(), 0u);
}

}  // namespace
}  // namespace aspectlab::server
