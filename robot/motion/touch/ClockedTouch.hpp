// A Touch decorator that drives the injected clock (utils/Clock.hpp, motion.clock=dcm): it moves
// the SensorClock to each frame's DCM timestamp, so the rest of runswift runs on the time
// libagent stamps the sensors with (in the lockstep simulator, the simulation's). The Motion
// thread is clocked by libagent's semaphore already; this only passes the time on.
//
// The clock moves to a frame's stamp when Motion asks for the next frame, i.e. once its tick on
// that frame has written the blackboard: whoever sees the clock read t finds Motion's section
// for the frame stamped t. That is also where a lockstep Perception tick holds Motion (and so
// the simulation) until it is done.
#pragma once

#include <memory>

#include "motion/touch/Touch.hpp"
#include "utils/Clock.hpp"

class ClockedTouch final : public Touch {
 public:
  ClockedTouch(std::unique_ptr<Touch> child, std::shared_ptr<rstime::SensorClock> clock)
      : child_(std::move(child)), clock_(std::move(clock)) {}
  TouchFrame read() override {
    if (pendingUs_) clock_->advanceTo(pendingUs_);
    TouchFrame f = child_->read();
    pendingUs_ = f.timestamp;
    return f;
  }

 private:
  std::unique_ptr<Touch> child_;
  std::shared_ptr<rstime::SensorClock> clock_;
  rstime::Microseconds pendingUs_ = 0;  // the last frame's stamp, passed on at the next read
};
