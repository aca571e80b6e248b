#include "core/SafetySit.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace libagent {

JointArray crouchPose(float lean) {
  using namespace body::Joints;
  const auto& L = limits;
  JointArray p{};  // every joint not set below is 0
  const float knee = std::min(L[LKneePitch].max, L[RKneePitch].max) - kLimitMargin;
  const float ankle = std::max(L[LAnklePitch].min, L[RAnklePitch].min) + kLimitMargin;
  const float hip = -(knee + ankle) - lean;
  p[LKneePitch] = p[RKneePitch] = knee;
  p[LAnklePitch] = p[RAnklePitch] = ankle;
  p[LHipPitch] = p[RHipPitch] = hip;
  p[LShoulderPitch] = p[RShoulderPitch] = std::numbers::pi_v<float> / 2 - lean;
  p[LShoulderRoll] = L[LShoulderRoll].min + kArmLimitMargin;
  p[RShoulderRoll] = L[RShoulderRoll].max - kArmLimitMargin;
  p[LElbowRoll] = L[LElbowRoll].max - kArmLimitMargin;
  p[RElbowRoll] = L[RElbowRoll].min + kArmLimitMargin;
  for (std::size_t j = 0; j < NUM; ++j) p[j] = std::clamp(p[j], L[j].min, L[j].max);
  return p;
}

bool heldAfterSit(std::size_t joint) {
  using namespace body::Joints;
  switch (joint) {
    case LHipYawPitch:
    case LHipRoll:
    case RHipRoll:
    case LHipPitch:
    case RHipPitch:
    case LAnkleRoll:
    case RAnkleRoll:
      return true;
    default:
      return false;
  }
}

void SafetySit::start(const JointArray& from, const SitConfig& config) {
  config_ = config;
  const bool holding = config.holdStiffness > 0.0f;
  to_ = crouchPose(holding ? kHoldTorsoLean : kTorsoLean);
  for (std::size_t j = 0; j < body::Joints::NUM; ++j)
    end_[j] = holding && heldAfterSit(j) ? std::min(config.holdStiffness, config.stiffness) : 0.0f;
  from_ = from;
  // smoothstep peaks at 1.5 x distance / duration.
  float seconds = config.minSeconds;
  for (std::size_t j = 0; j < body::Joints::NUM; ++j) {
    const auto& lim = body::Joints::limits[j];
    from_[j] = std::isfinite(from_[j]) ? std::clamp(from_[j], lim.min, lim.max) : to_[j];
    const float dist = std::fabs(to_[j] - from_[j]);
    seconds = std::max(seconds, 1.5f * dist / (config.velocityFraction * lim.maxVelocity));
  }
  sitCycles_ = std::max(1, static_cast<int>(std::ceil(seconds / config.cycleSeconds)));
  relaxCycles_ = std::max(0, static_cast<int>(std::ceil(config.relaxSeconds / config.cycleSeconds)));
  cycle_ = 0;
}

void SafetySit::step(JointArray& angles, JointArray& stiffnesses) {
  ++cycle_;
  if (cycle_ <= sitCycles_) {
    const float s = static_cast<float>(cycle_) / static_cast<float>(sitCycles_);
    const float w = s * s * (3.0f - 2.0f * s);
    for (std::size_t j = 0; j < body::Joints::NUM; ++j) {
      angles[j] = from_[j] + (to_[j] - from_[j]) * w;
      stiffnesses[j] = config_.stiffness;
    }
    return;
  }
  const int r = cycle_ - sitCycles_;
  const float left = relaxCycles_ > 0
                         ? std::max(0.0f, 1.0f - static_cast<float>(r) / static_cast<float>(relaxCycles_))
                         : 0.0f;
  for (std::size_t j = 0; j < body::Joints::NUM; ++j) {
    angles[j] = to_[j];
    stiffnesses[j] = end_[j] + (config_.stiffness - end_[j]) * left;
  }
}

void SafetySit::hold(JointArray& angles, JointArray& stiffnesses) const {
  angles = to_;
  stiffnesses = end_;
}

}  // namespace libagent
