// A first-order low-pass filter, y += a (x - y): the form of every filter in §6.8.4
// (filLowZMPF = 0.99 filLowZMPF + 0.01 x is a = 0.01). `fromCutoff` gives the coefficient
// for a cut-off frequency at the 100 Hz motion rate.
#pragma once

#include <cmath>

namespace motion_sensors {

class LowPass {
 public:
  explicit LowPass(float a = 1.0f) : a_(a) {}
  // a = 1 - exp(-2 pi fc dt): the discrete equivalent of an RC filter with cut-off fc.
  static LowPass fromCutoff(float cutoffHz, float dtS = 0.01f) {
    return LowPass(1.0f - std::exp(-2.0f * 3.14159265f * cutoffHz * dtS));
  }
  float update(float x) {
    if (!primed_) {
      y_ = x;  // start at the first sample rather than ramping up from 0
      primed_ = true;
    } else {
      y_ += a_ * (x - y_);
    }
    return y_;
  }
  float value() const { return y_; }
  float coefficient() const { return a_; }
  void reset() { primed_ = false, y_ = 0; }
  void reset(float y) { primed_ = true, y_ = y; }

 private:
  float a_;
  float y_ = 0;
  bool primed_ = false;
};

}  // namespace motion_sensors
