#include "motion/generator/StandGenerator.hpp"

#include <algorithm>
#include <cmath>

#include "motion/generator/Poses.hpp"
#include "types/Coords.hpp"

StandGenerator::StandGenerator(float minDurationMs, float speedFraction, float stiffness)
    : minDurationMs_(minDurationMs), speedFraction_(speedFraction), stiffness_(stiffness),
      to_(poses::stand()) {}

JointValues StandGenerator::makeJoints(const ActionCommand::All&, const SensorValues& sensors,
                                       Odometry&) {
  if (!started_) {
    from_ = sensors.jointAngles;
    // A cosine ease peaks at pi/2 times the mean velocity.
    durationMs_ = minDurationMs_;
    for (std::size_t j = 0; j < body::Joints::NUM; ++j) {
      const float vmax = body::Joints::limits[j].maxVelocity * speedFraction_;  // rad/s
      const float needMs = 1000.0f * (units::PI / 2) * std::abs(to_[j] - from_[j]) / vmax;
      durationMs_ = std::max(durationMs_, needMs);
    }
    tMs_ = 0;
    started_ = moving_ = true;
  }
  JointValues out;
  tMs_ = std::min(tMs_ + 10.0f, durationMs_);
  const float s = durationMs_ > 0 ? tMs_ / durationMs_ : 1.0f;
  const float ease = (1.0f - std::cos(units::PI * s)) / 2.0f;
  for (std::size_t j = 0; j < body::Joints::NUM; ++j)
    out.angles[j] = from_[j] + (to_[j] - from_[j]) * ease;
  out.stiffnesses.fill(stiffness_);
  moving_ = s < 1.0f;
  return out;
}
