// One clock, injected (architecture.md): modules ask the Clock they are given, never the system
// clock, so rates, "seen at" stamps and timeouts mean the same on a robot, in the lockstep
// simulator and (later) in replay. Times are integer microseconds (rstime::Microseconds).
//
//   MonotonicClock  the robot, and anything else that runs in real time: CLOCK_MONOTONIC
//                   (utils/time.hpp), the clock libagent stamps the DCM's sensor frames with.
//   SensorClock     the simulator (clock.source=dcm): the newest sensor frame's DCM timestamp,
//                   advanced by the Motion thread on every frame (ClockedTouch), so it runs at
//                   the simulation's speed, whatever that is in wall time (20x with no cameras,
//                   slower than real time with them), and stands still while the simulation does.
//   (replay)        a recording's stamps, the same way.
//
// Which times are wall time and which the injected clock:
//   injected  Perception's 30 Hz period without a camera (the watcher's ThreadSpec::clock), every
//             "seen at"/"received at" stamp that another module compares (OwnState::ballSeenUs,
//             team packets' receivedUs and uptime, the GameController's packet times and
//             timeouts), the team transmitter's 5 Hz, localisation's and behaviour's ages (on the
//             sensor and frame stamps, which are this clock already);
//   wall      a tick's duration and overruns (ThreadWatcher: a real robot's CPU budget is wall
//             time), llog's line stamps, the exit summary's "ran for", how long a socket or
//             futex wait may block, and liveness timeouts that must fire while the simulation is
//             stopped (libagent's agent.timeout_ms, the sim camera's timeout, module restart
//             back-off). Those use rstime::nowUs() directly.
#pragma once

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <mutex>

#include "utils/time.hpp"

namespace rstime {

class Clock {
 public:
  virtual ~Clock() = default;
  virtual Microseconds nowUs() const = 0;
  // Blocks until nowUs() >= t or for at most maxWallUs of wall time, whichever comes first;
  // true if the clock reached t. Callers that must notice a shutdown wait in slices.
  virtual bool waitUntilUs(Microseconds t, Microseconds maxWallUs) const = 0;
  // The same for a periodic thread's next tick (ThreadWatcher). A clock that runs in lockstep
  // with its threads (SensorClock) does not move past t until the caller has finished that tick
  // and waits again; the others just wait.
  virtual bool waitForTickUs(Microseconds t, Microseconds maxWallUs) const { return waitUntilUs(t, maxWallUs); }
  // The periodic thread stops ticking (it ends): nothing waits for its tick any more.
  virtual void ticksEnded() const {}
  virtual const char* name() const = 0;
};

class MonotonicClock final : public Clock {
 public:
  Microseconds nowUs() const override { return rstime::nowUs(); }
  bool waitUntilUs(Microseconds t, Microseconds maxWallUs) const override {
    const Microseconds limit = rstime::nowUs() + maxWallUs;
    sleepUntilUs(std::min(t, limit));
    return t <= limit;
  }
  const char* name() const override { return "monotonic"; }
};

// The process's monotonic clock (stateless; for defaults and tests).
inline const Clock& monotonicClock() {
  static const MonotonicClock c;
  return c;
}

// Lockstep: a periodic thread's tick (waitForTickUs: Perception without a camera) that falls due
// at or before the new time holds advanceTo() until the tick is done, so the simulation, which
// waits for Motion, waits for it too, and Perception runs 30 cycles a simulated second however
// fast the simulation goes. The hold gives up after holdMaxWallUs of wall time (a thread that
// stopped, or hangs; counted in holdTimeouts()).
class SensorClock final : public Clock {
 public:
  explicit SensorClock(Microseconds holdMaxWallUs = 200'000) : holdMaxWallUs_(holdMaxWallUs) {}

  // The Motion thread, once per sensor frame: time moves to `t` (never backwards: an older
  // stamp, e.g. from a restarted libagent, is ignored until time passes it).
  void advanceTo(Microseconds t) {
    Microseconds cur = now_.load();
    while (t > cur && !now_.compare_exchange_weak(cur, t)) {
    }
    if (t <= cur) return;
    if (first_.load(std::memory_order_relaxed) == 0) first_.store(t, std::memory_order_relaxed);
    std::unique_lock<std::mutex> lock(mutex_);  // a waiter between its check and its wait sees t
    cv_.notify_all();
    if (!tickRunning_ && tickDueUs_ > t) return;
    if (!cv_.wait_for(lock, std::chrono::microseconds(holdMaxWallUs_), [&] { return !tickRunning_ && tickDueUs_ > t; })) {
      tickRunning_ = false;  // give that tick up; the next one holds again
      ++holdTimeouts_;
    }
  }
  Microseconds nowUs() const override { return now_.load(); }
  bool waitUntilUs(Microseconds t, Microseconds maxWallUs) const override {
    if (nowUs() >= t) return true;
    std::unique_lock<std::mutex> lock(mutex_);
    return cv_.wait_for(lock, std::chrono::microseconds(std::max<Microseconds>(maxWallUs, 0)),
                        [&] { return nowUs() >= t; });
  }
  bool waitForTickUs(Microseconds t, Microseconds maxWallUs) const override {
    std::unique_lock<std::mutex> lock(mutex_);
    tickRunning_ = false;  // the previous tick is done: a held advanceTo() may go on
    tickDueUs_ = t;
    cv_.notify_all();
    const bool reached = cv_.wait_for(lock, std::chrono::microseconds(std::max<Microseconds>(maxWallUs, 0)),
                                      [&] { return nowUs() >= t; });
    tickDueUs_ = kNever;
    tickRunning_ = reached;  // holds the clock until this thread waits again
    if (reached && firstTickUs_ == 0) firstTickUs_ = nowUs();
    if (reached) cv_.notify_all();
    return reached;
  }
  void ticksEnded() const override {
    std::lock_guard<std::mutex> lock(mutex_);
    tickDueUs_ = kNever;
    tickRunning_ = false;
    cv_.notify_all();
  }
  const char* name() const override { return "dcm"; }
  std::uint64_t holdTimeouts() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return holdTimeouts_;
  }
  // The first stamp it was advanced to, and the time of the first tick waitForTickUs() let
  // through (0: none yet), for the exit summary's clock span.
  Microseconds firstUs() const { return first_.load(std::memory_order_relaxed); }
  Microseconds firstTickUs() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return firstTickUs_;
  }

 private:
  static constexpr Microseconds kNever = INT64_MAX;
  const Microseconds holdMaxWallUs_;
  std::atomic<Microseconds> now_{0};
  std::atomic<Microseconds> first_{0};
  mutable std::mutex mutex_;
  mutable std::condition_variable cv_;
  mutable Microseconds tickDueUs_ = kNever;  // the periodic thread's next tick (under mutex_)
  mutable bool tickRunning_ = false;         // it is in that tick
  mutable Microseconds firstTickUs_ = 0;
  std::uint64_t holdTimeouts_ = 0;
};

}  // namespace rstime
