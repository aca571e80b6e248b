// One clock, injected (utils/Clock.hpp): the SensorClock follows the stamps it is given, a wait
// on it ends when the clock (not the wall) reaches the time, and a periodic thread's tick holds
// the clock until it is done (lockstep); the watcher's period runs on the clock it is given.
#include <gtest/gtest.h>

#include <atomic>
#include <thread>

#include "CountingModule.hpp"
#include "thread/ThreadWatcher.hpp"
#include "utils/Clock.hpp"

namespace {

TEST(SensorClock, FollowsTheStampsAndNeverGoesBack) {
  rstime::SensorClock c;
  EXPECT_EQ(c.nowUs(), 0);
  c.advanceTo(1'000'000);
  c.advanceTo(1'010'000);
  c.advanceTo(900'000);  // an older stamp (a restarted libagent) is ignored
  EXPECT_EQ(c.nowUs(), 1'010'000);
  EXPECT_EQ(c.firstUs(), 1'000'000);
  EXPECT_STREQ(c.name(), "dcm");
}

TEST(SensorClock, AWaitEndsWhenTheClockGetsThereNotTheWall) {
  rstime::SensorClock c;
  c.advanceTo(1'000'000);
  EXPECT_FALSE(c.waitUntilUs(1'050'000, 20'000));  // 20 ms of wall time pass, the clock stands
  EXPECT_TRUE(c.waitUntilUs(1'000'000, 0));
  std::thread motion([&] {
    for (rstime::Microseconds t = 1'010'000; t <= 1'100'000; t += 10'000) c.advanceTo(t);
  });
  EXPECT_TRUE(c.waitUntilUs(1'050'000, 5'000'000));
  EXPECT_GE(c.nowUs(), 1'050'000);
  motion.join();
}

TEST(SensorClock, ATickDueHoldsTheClockUntilItIsDone) {
  rstime::SensorClock c(5'000'000);
  c.advanceTo(1'000'000);
  std::atomic<int> ticks{0};
  std::atomic<bool> inTick{false}, overlapped{false}, stop{false};
  std::thread perception([&] {
    rstime::Microseconds next = 1'033'333;
    while (!stop) {
      if (!c.waitForTickUs(next, 100'000)) continue;
      inTick = true;
      std::this_thread::sleep_for(std::chrono::milliseconds(2));  // a slow tick
      ++ticks;
      inTick = false;
      next += 33'333;
    }
  });
  std::this_thread::sleep_for(std::chrono::milliseconds(20));  // perception waits for its tick
  // Motion: 100 frames of 10 ms. No frame may pass while a tick is running.
  for (rstime::Microseconds t = 1'010'000; t <= 2'000'000; t += 10'000) {
    c.advanceTo(t);
    if (inTick) overlapped = true;
  }
  stop = true;
  perception.join();
  EXPECT_FALSE(overlapped) << "advanceTo returned while a tick it made due was still running";
  EXPECT_EQ(ticks, 30);  // due at 1.033333 + k x 0.033333 s up to 2.0 s (k = 0..29): none skipped
  EXPECT_EQ(c.holdTimeouts(), 0u);
}

TEST(SensorClock, AHoldGivesUpAfterItsWallTime) {
  rstime::SensorClock c(10'000);
  c.advanceTo(1'000'000);
  std::atomic<bool> ticked{false};
  std::thread perception([&] { ticked = c.waitForTickUs(1'010'000, 1'000'000); });  // then never waits again
  while (!ticked) c.advanceTo(c.nowUs() + 10'000);
  perception.join();
  c.advanceTo(c.nowUs() + 10'000);  // its tick never ends: held for 10 ms, then given up
  EXPECT_EQ(c.holdTimeouts(), 1u);
  c.advanceTo(c.nowUs() + 10'000);  // and not again
  EXPECT_EQ(c.holdTimeouts(), 1u);
}

using coretest::Counter;

TEST(ThreadWatcher, APeriodRunsOnTheClockItIsGiven) {
  auto clock = std::make_shared<rstime::SensorClock>();
  clock->advanceTo(1'000'000);
  std::atomic<long> ticks{0};
  ThreadWatcher w;
  ThreadSpec spec{"perception", [&] { return std::make_unique<Counter>(ticks); }, 33'333, 0, 0};
  spec.clock = clock;
  w.start(std::move(spec));
  std::this_thread::sleep_for(std::chrono::milliseconds(100));  // wall time alone: one tick at most
  const long before = ticks.load();
  EXPECT_LE(before, 1);
  // 10 simulated seconds, as fast as it goes: 30 a second of it.
  for (rstime::Microseconds t = 1'010'000; t <= 11'000'000; t += 10'000) clock->advanceTo(t);
  w.requestStop();
  w.join();
  EXPECT_NEAR(static_cast<double>(ticks.load() - before), 300.0, 1.0);
}

}  // namespace
