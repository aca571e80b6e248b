// The one clock of the system: CLOCK_MONOTONIC in integer microseconds. Every timestamp in
// runswift, libagent and the simulator's real-time mode is on this clock.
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
