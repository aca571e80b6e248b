// The system's monotonic clock: CLOCK_MONOTONIC in integer microseconds (and nanoseconds). On a
// robot every timestamp in runswift and libagent is on this clock. runswift's modules do not
// call it for data times: they ask the rstime::Clock they are given (utils/Clock.hpp says which
// times are wall time and which the injected clock).
#pragma once

#include <cstdint>
#include <ctime>

namespace rstime {

using Microseconds = std::int64_t;

inline Microseconds nowUs() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<Microseconds>(ts.tv_sec) * 1'000'000 + ts.tv_nsec / 1000;
}

// The same clock in nanoseconds (latency stamps in the shared block, per-stage timings). libagent
// reads it through its own copy, block/BlockClock.hpp; BlockTest checks that both read one clock.
inline std::uint64_t nowNs() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<std::uint64_t>(ts.tv_sec) * 1'000'000'000u + static_cast<std::uint64_t>(ts.tv_nsec);
}

inline timespec toTimespec(Microseconds us) {
  timespec ts{};
  ts.tv_sec = us / 1'000'000;
  ts.tv_nsec = (us % 1'000'000) * 1000;
  return ts;
}

// Sleeps until the absolute monotonic time `deadline`; returns at once if it has passed.
// Absolute deadlines keep a periodic loop from drifting (the Null touch's 100 Hz clock).
inline void sleepUntilUs(Microseconds deadline) {
  const timespec ts = toTimespec(deadline);
  while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, nullptr) != 0) {
    // EINTR: a signal (e.g. the watcher's) woke us early; sleep the rest.
  }
}

inline void sleepForUs(Microseconds us) { sleepUntilUs(nowUs() + us); }

}  // namespace rstime
