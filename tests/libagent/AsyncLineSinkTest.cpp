// core/AsyncLineSink: the NaoQi glue's logger and speaker. Lines arrive in order on the worker,
// a full queue drops (never blocks the pushing DCM thread), and the destructor delivers what
// was queued before it.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdint>
#include <stdexcept>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "core/AsyncLineSink.hpp"

using libagent::AsyncLineSink;

TEST(AsyncLineSink, DeliversEveryLineInOrderBeforeItIsDestroyed) {
  std::vector<std::string> got;
  std::thread::id workerId;
  {
    AsyncLineSink sink(
        [&](const std::string& line) {
          workerId = std::this_thread::get_id();
          got.push_back(line);
        },
        /*capacity=*/1000);
    for (int i = 0; i < 100; ++i) {
      // A failed try-lock (the worker swapping the queue) may drop a line: retry until taken, so
      // the test checks order and delivery, not the scheduler.
      while (!sink.push("line " + std::to_string(i))) std::this_thread::yield();
    }
  }
  ASSERT_EQ(got.size(), 100u);
  for (int i = 0; i < 100; ++i) EXPECT_EQ(got[static_cast<std::size_t>(i)], "line " + std::to_string(i));
  EXPECT_NE(workerId, std::this_thread::get_id());
}

TEST(AsyncLineSink, AFullQueueDropsAndCountsInsteadOfBlocking) {
  std::mutex gate;
  gate.lock();  // the sink blocks (a speech engine busy for seconds) until the test opens it
  std::atomic<bool> entered{false};
  std::atomic<int> delivered{0};
  {
    AsyncLineSink sink(
        [&](const std::string&) {
          entered = true;
          std::lock_guard<std::mutex> wait(gate);
          ++delivered;
        },
        /*capacity=*/3);
    while (!sink.push("first")) std::this_thread::yield();
    while (!entered) std::this_thread::yield();  // the worker holds "first", blocked in the sink
    for (int i = 0; i < 3; ++i)
      while (!sink.push("queued")) std::this_thread::yield();
    const std::uint64_t before = sink.dropped();
    // Were push() to wait for the blocked sink, the test would hang here, not fail.
    for (int i = 0; i < 50; ++i) EXPECT_FALSE(sink.push("dropped"));
    EXPECT_EQ(sink.dropped(), before + 50);
    gate.unlock();
  }
  EXPECT_EQ(delivered.load(), 4);  // "first" and the three queued behind it
}

TEST(AsyncLineSink, AThrowingSinkLosesOnlyItsLine) {
  std::vector<std::string> got;
  {
    AsyncLineSink sink(
        [&](const std::string& line) {
          if (line == "bad") throw std::runtime_error("closed");
          got.push_back(line);
        },
        /*capacity=*/10);
    for (const char* l : {"a", "bad", "b"})
      while (!sink.push(l)) std::this_thread::yield();
  }
  EXPECT_EQ(got, (std::vector<std::string>{"a", "b"}));
}
