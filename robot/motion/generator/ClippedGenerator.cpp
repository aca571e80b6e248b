#include "motion/generator/ClippedGenerator.hpp"

#include <algorithm>
#include <cmath>

ClippedGenerator::ClippedGenerator(std::unique_ptr<Generator> inner) : inner_(std::move(inner)) {}

void ClippedGenerator::reset() {
  inner_->reset();
  haveLast_ = false;
}

JointValues ClippedGenerator::makeJoints(const ActionCommand::All& request,
                                         const SensorValues& sensors, Odometry& odometry) {
  JointValues j = inner_->makeJoints(request, sensors, odometry);
  if (!haveLast_) {
    // Start from where the joints are, so the first command cannot jump either.
    last_.angles = sensors.jointAngles;
    last_.stiffnesses = sensors.jointStiffnesses;
    haveLast_ = true;
  }
  for (std::size_t i = 0; i < body::Joints::NUM; ++i) {
    const body::Joints::Limits& lim = body::Joints::limits[i];
    float a = j.angles[i];
    if (!std::isfinite(a)) {
      a = last_.angles[i];
      ++rejectedNaN_;
    }
    if (a < lim.min || a > lim.max) {
      a = std::clamp(a, lim.min, lim.max);
      ++clippedRange_;
    }
    // A limp joint moves with gravity, not with the command: only limit stiff joints.
    if (j.stiffnesses[i] > 0) {
      const float maxStep = lim.maxVelocity * kCycleSeconds;
      const float from = std::clamp(last_.angles[i], lim.min, lim.max);
      if (std::abs(a - from) > maxStep) {
        a = from + std::copysign(maxStep, a - from);
        ++clippedVelocity_;
      }
    }
    j.angles[i] = a;
    float s = j.stiffnesses[i];
    if (!std::isfinite(s)) {
      s = last_.stiffnesses[i];
      ++rejectedNaN_;
    }
    j.stiffnesses[i] = s < 0 ? s : std::min(s, 1.0f);  // < 0 means "unchanged" to the DCM
  }
  // While limp, track the measured angles so that stiffening does not snap back.
  for (std::size_t i = 0; i < body::Joints::NUM; ++i)
    last_.angles[i] = j.stiffnesses[i] > 0 ? j.angles[i] : sensors.jointAngles[i];
  last_.stiffnesses = j.stiffnesses;
  return j;
}
