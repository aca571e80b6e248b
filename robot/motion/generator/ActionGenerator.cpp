#include "motion/generator/ActionGenerator.hpp"

#include <cmath>

#include "types/Coords.hpp"

ActionGenerator::ActionGenerator(std::string name, std::vector<Keyframe> script)
    : name_(std::move(name)), script_(std::move(script)) {}

void ActionGenerator::reset() {
  running_ = false;
  started_ = false;
  index_ = 0;
  tMs_ = 0;
  heldMs_ = 0;
  recentCount_ = 0;
}

float ActionGenerator::totalDurationMs() const {
  float t = 0;
  for (const Keyframe& k : script_) t += k.durationMs;
  return t;
}

bool ActionGenerator::arrived(const Keyframe& to, const SensorValues& sensors) {
  float worst = 0;
  for (std::size_t j = 0; j < body::Joints::NUM; ++j)
    worst = std::max(worst, std::fabs(sensors.jointAngles[j] - to.angles[j]));
  if (worst < kArriveRad) return true;
  recent_[static_cast<std::size_t>(recentCount_ % (kStillCycles + 1))] = sensors.jointAngles;
  ++recentCount_;
  if (recentCount_ <= kStillCycles) return false;
  // Stalled: every joint within kStillRad of where it was kStillCycles ago.
  const auto& then = recent_[static_cast<std::size_t>(recentCount_ % (kStillCycles + 1))];
  for (std::size_t j = 0; j < body::Joints::NUM; ++j)
    if (std::fabs(sensors.jointAngles[j] - then[j]) > kStillRad) return false;
  return true;
}

JointValues ActionGenerator::makeJoints(const ActionCommand::All&, const SensorValues& sensors,
                                        Odometry&) {
  if (!started_) {
    from_.angles = sensors.jointAngles;
    from_.stiffness = script_.front().stiffness;
    started_ = running_ = true;
    index_ = 0;
    tMs_ = 0;
    heldMs_ = 0;
    recentCount_ = 0;
  }
  JointValues out;
  if (!running_) {  // finished: hold the last pose
    out.angles = script_.back().angles;
    out.stiffnesses.fill(script_.back().stiffness);
    return out;
  }
  const Keyframe& to = script_[index_];
  bool done = false;
  if (tMs_ < to.durationMs) {
    tMs_ += 10.0f;  // one DCM cycle
    const float s = std::min(1.0f, tMs_ / to.durationMs);
    const float ease = (1.0f - std::cos(units::PI * s)) / 2.0f;
    for (std::size_t j = 0; j < body::Joints::NUM; ++j)
      out.angles[j] = from_.angles[j] + (to.angles[j] - from_.angles[j]) * ease;
    done = s >= 1.0f && to.holdMs <= 0;
  } else {  // holding the pose until the joints arrive
    out.angles = to.angles;
    heldMs_ += 10.0f;
    done = heldMs_ >= to.holdMs || arrived(to, sensors);
  }
  out.stiffnesses.fill(to.stiffness);
  if (done) {
    from_ = to;
    tMs_ = 0;
    heldMs_ = 0;
    recentCount_ = 0;
    if (++index_ == script_.size()) running_ = false;
  }
  return out;
}
