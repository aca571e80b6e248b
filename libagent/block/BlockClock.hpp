// The shared block's clock (§3.1): CLOCK_MONOTONIC in integer microseconds and nanoseconds.
// libagent stamps every sensor frame with it and runswift every command frame, and each side
// compares the other's stamps with its own reading (latency, timeouts), so both must read the
// same clock: CLOCK_MONOTONIC, as runswift's utils/time.hpp does. It lives here, not in
// runswift's utils, so that libagent (the small part inside NaoQi, §3.1.1) includes nothing of
// runswift but the shared block's types.
#pragma once

#include <cstdint>
#include <ctime>

namespace agentblock {

using Microseconds = std::int64_t;

inline Microseconds nowUs() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<Microseconds>(ts.tv_sec) * 1'000'000 + ts.tv_nsec / 1000;
}

inline std::uint64_t nowNs() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<std::uint64_t>(ts.tv_sec) * 1'000'000'000u + static_cast<std::uint64_t>(ts.tv_nsec);
}

// An absolute CLOCK_MONOTONIC deadline for sem_clockwait / futex waits.
inline timespec toTimespec(Microseconds us) {
  timespec ts{};
  ts.tv_sec = us / 1'000'000;
  ts.tv_nsec = (us % 1'000'000) * 1000;
  return ts;
}

}  // namespace agentblock
