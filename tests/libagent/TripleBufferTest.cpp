// The triple buffer under a real multi-core race: a reader never sees a torn frame, frames only
// go forward, and it always gets the newest one available.
#include <gtest/gtest.h>

#include <array>
#include <atomic>
#include <cstdint>
#include <thread>

#include "block/TripleBuffer.hpp"

using agentblock::TripleBuffer;

namespace {
struct Frame {
  std::uint64_t sequence;
  std::array<std::uint64_t, 60> payload;  // every word = sequence * 7: torn if not
};
}  // namespace

TEST(TripleBuffer, StatesArePermutations) {
  using TB = TripleBuffer<Frame>;
  EXPECT_TRUE(TB::valid(TB::pack(0, 1, 2, false)));
  EXPECT_TRUE(TB::valid(TB::pack(2, 0, 1, true)));
  EXPECT_FALSE(TB::valid(TB::pack(1, 1, 2, false)));
  EXPECT_FALSE(TB::valid(TB::pack(3, 1, 2, false)));
  EXPECT_FALSE(TB::valid(0xFFFFFFFFu));
}

TEST(TripleBuffer, TakeReturnsTheNewestAndNothingTwice) {
  auto tb = std::make_unique<TripleBuffer<Frame>>();
  tb->init();
  EXPECT_FALSE(tb->take());
  for (std::uint64_t s = 1; s <= 3; ++s) {
    tb->writeSlot().sequence = s;
    tb->publish();
  }
  ASSERT_TRUE(tb->take());
  EXPECT_EQ(tb->readSlot().sequence, 3u);
  EXPECT_FALSE(tb->take());
  EXPECT_EQ(tb->readSlot().sequence, 3u);  // still readable
  tb->writeSlot().sequence = 4;
  tb->publish();
  ASSERT_TRUE(tb->take());
  EXPECT_EQ(tb->readSlot().sequence, 4u);
}

TEST(TripleBuffer, NoTornOrBackwardFramesAcrossThreads) {
  auto tb = std::make_unique<TripleBuffer<Frame>>();
  tb->init();
  constexpr std::uint64_t kFrames = 300000;
  std::atomic<bool> done{false};
  std::thread writer([&] {
    for (std::uint64_t s = 1; s <= kFrames; ++s) {
      Frame& f = tb->writeSlot();
      f.sequence = s;
      f.payload.fill(s * 7);
      tb->publish();
    }
    done = true;
  });
  std::uint64_t last = 0, taken = 0, torn = 0, backwards = 0;
  while (true) {
    const bool finished = done.load();
    if (tb->take()) {
      const Frame& f = tb->readSlot();
      for (auto w : f.payload)
        if (w != f.sequence * 7) ++torn;
      if (f.sequence <= last) ++backwards;
      last = f.sequence;
      ++taken;
    } else if (finished) {
      break;
    }
  }
  writer.join();
  EXPECT_EQ(torn, 0u);
  EXPECT_EQ(backwards, 0u);
  EXPECT_EQ(last, kFrames);  // the newest frame is always there to take in the end
  EXPECT_GT(taken, 0u);
}
