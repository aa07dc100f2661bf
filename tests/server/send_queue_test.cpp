#include "server/send_queue.hpp"

#include <gtest/gtest.h>

namespace aspectlab::server {
namespace {

OutFrame frame(std::uint32_t channel, bool droppable, std::size_t bytes = 10) {
  return {std::string(bytes, 'x'), nullptr, true, droppable, channel};
}

TEST(SendQueue, ANewerBeliefReplacesTheQueuedStaleOne) {
  SendQueue q(100, 1 << 20);
  EXPECT_EQ(q.push(frame(2, true), false), 0u);
  EXPECT_EQ(q.push(frame(3, false), false), 0u);
  EXPECT_EQ(q.push(frame(2, true), false), 1u);  // the first /belief is stale now
  ASSERT_EQ(q.size(), 2u);
  EXPECT_EQ(q.front().channel, 3u);
}

// Two trials running at once: each one's newest belief stays queued; neither replaces the other's.
TEST(SendQueue, ABeliefReplacesOnlyTheStaleOneOfItsOwnTask) {
  SendQueue q(100, 1 << 20);
  OutFrame a = frame(2, true), b = frame(2, true);
  a.stream = 7;
  b.stream = 8;
  EXPECT_EQ(q.push(a, false), 0u);
  EXPECT_EQ(q.push(b, false), 0u);  // another task's: kept
  EXPECT_EQ(q.push(a, false), 1u);  // task 7's newer belief: its stale one goes
  ASSERT_EQ(q.size(), 2u);
  EXPECT_EQ(q.front().stream, 8);
}

TEST(SendQueue, TheFrameInFlightIsNeverDropped) {
  SendQueue q(100, 1 << 20);
  q.push(frame(2, true), false);
  EXPECT_EQ(q.push(frame(2, true), true), 0u);  // front is being written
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
