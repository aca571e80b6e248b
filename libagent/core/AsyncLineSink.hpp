// Lines handed from the DCM's real-time thread to a worker thread that writes or speaks them.
// The Agent logs and speaks from preCycle/postCycle (§3.1.1: the DCM calls them every 10 ms)
// and its Logger and Speaker must not block (core/AgentApi.hpp); writing a log line can block
// on a full pipe and speaking takes seconds. The NaoQi glue gives the Agent a logger and a
// speaker built on this, so libagent needs nothing of runswift's llog or speech (issue 12).
//
// push() never waits: if the worker holds the queue at that instant, or the queue already holds
// `capacity` lines, the line is dropped and counted (a lost log line is better than a late
// DCM cycle). The destructor hands the worker what is queued, waits for it and joins.
#pragma once

#include <atomic>
#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <deque>
#include <functional>
#include <mutex>
#include <string>
#include <string_view>
#include <thread>

namespace libagent {

class AsyncLineSink {
 public:
  using Sink = std::function<void(const std::string& line)>;

  // `sink` runs on the worker thread only, one line at a time, in the order pushed.
  AsyncLineSink(Sink sink, std::size_t capacity);
  ~AsyncLineSink();
  AsyncLineSink(const AsyncLineSink&) = delete;
  AsyncLineSink& operator=(const AsyncLineSink&) = delete;

  // Queues `line`; false if it was dropped. Never blocks, never throws.
  bool push(std::string_view line) noexcept;
  std::uint64_t dropped() const noexcept;

 private:
  void run();

  Sink sink_;
  const std::size_t capacity_;
  mutable std::mutex mutex_;
  std::condition_variable wake_;
  std::deque<std::string> queue_;
  bool stopping_ = false;
  std::atomic<std::uint64_t> dropped_{0};
  std::thread worker_;
};

}  // namespace libagent
