#include "motion/touch/NullTouch.hpp"

NullTouch::NullTouch() : next_(rstime::nowUs() + kCycleUs) {
  using namespace body;
  SensorValues& s = frame_.sensors;
  s.sensors[Sensors::InertialAccZ] = -9.81f;  // the Nao's accelerometer reads -g on z at rest
  for (std::size_t i = Sensors::LFootFsrFrontLeft; i <= Sensors::RFootFsrRearRight; ++i)
    s.sensors[i] = 4.84f / 8;  // the V3.2 model's mass, spread over the 8 FSRs
  s.sensors[Sensors::BatteryCharge] = 1.0f;
  s.jointTemperatures.fill(30.0f);
  s.sonar.fill(Sonar::MAX_RANGE);
}

TouchFrame NullTouch::read() {
  rstime::sleepUntilUs(next_);
  const rstime::Microseconds now = rstime::nowUs();
  frame_.missedFrames = 0;
  // A late reader (debugger, overloaded machine) skips cycles like a real DCM would.
  while (next_ + kCycleUs <= now) {
    next_ += kCycleUs;
    ++frame_.sequence;
    ++frame_.missedFrames;
  }
  frame_.timestamp = next_;
  ++frame_.sequence;
  next_ += kCycleUs;
  return frame_;
}
