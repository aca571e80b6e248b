// Spoken warnings (§3.1.1): a joint hotter than 70 °C (current is limited from 75 °C, so the
// warning gives time to swap robots), and a low battery. Each fires once per crossing: after a
// warning the monitor is disarmed until the value has come back past the threshold by the
// hysteresis, so sensor noise around the threshold cannot make the robot chatter.
#pragma once

#include <array>
#include <cstddef>
#include <string>

#include "types/body.hpp"

namespace libagent {

// Armed -> (value crosses `threshold` in the warning direction) fires, disarmed ->
// (value back beyond threshold -/+ hysteresis) armed again. NaN values are ignored.
class Hysteresis {
 public:
  Hysteresis(float threshold, float hysteresis, bool warnAbove)
      : threshold_(threshold), hysteresis_(hysteresis), above_(warnAbove) {}
  bool update(float value);  // true on the cycle the warning fires
  bool armed() const { return armed_; }

 private:
  float threshold_, hysteresis_;
  bool above_;
  bool armed_ = true;
};

class HotJoints {
 public:
  HotJoints(float thresholdC, float hysteresisC);
  // Calls onHot(joint, temperature) for every joint that has just become too hot.
  template <typename F>
  void update(const std::array<float, body::Joints::NUM>& temperatures, F&& onHot) {
    for (std::size_t j = 0; j < body::Joints::NUM; ++j)
      if (joints_[j].update(temperatures[j])) onHot(j, temperatures[j]);
  }

 private:
  std::array<Hysteresis, body::Joints::NUM> joints_;
};

// "left knee pitch" for LKneePitch: flite reads camel case badly.
std::string spokenJointName(std::size_t joint);

}  // namespace libagent
