// NullTouch (§6.3.2): sensor readings for running runswift without a robot. It is clocked
// like the DCM: read() sleeps until the next 10 ms boundary (an absolute-deadline sleep, so it
// neither drifts nor spins) and returns a robot standing still: joints at zero, gravity on the
// accelerometer, weight on the feet, a full battery.
#pragma once

#include "motion/touch/Touch.hpp"

class NullTouch : public Touch {
 public:
  static constexpr rstime::Microseconds kCycleUs = 10'000;  // the DCM's 100 Hz
  NullTouch();
  TouchFrame read() override;

 private:
  TouchFrame frame_;
  rstime::Microseconds next_;
};
