#include "motion/generator/HeadGenerator.hpp"

#include <algorithm>

void HeadGenerator::apply(const ActionCommand::Head& r, const SensorValues& sensors,
                          JointValues& joints) {
  using namespace body::Joints;
  if (!started_) {
    yaw_ = sensors.jointAngles[HeadYaw];
    pitch_ = sensors.jointAngles[HeadPitch];
    started_ = true;
  }
  const float targetYaw = std::clamp(r.isRelative ? yaw_ + r.yaw : r.yaw, limits[HeadYaw].min,
                                     limits[HeadYaw].max);
  const float targetPitch = std::clamp(r.isRelative ? pitch_ + r.pitch : r.pitch,
                                       limits[HeadPitch].min, limits[HeadPitch].max);
  const float yawStep = limits[HeadYaw].maxVelocity * std::clamp(r.yawSpeed, 0.0f, 1.0f) * 0.01f;
  const float pitchStep = limits[HeadPitch].maxVelocity * std::clamp(r.pitchSpeed, 0.0f, 1.0f) * 0.01f;
  yaw_ += std::clamp(targetYaw - yaw_, -yawStep, yawStep);
  pitch_ += std::clamp(targetPitch - pitch_, -pitchStep, pitchStep);
  joints.angles[HeadYaw] = yaw_;
  joints.angles[HeadPitch] = pitch_;
  joints.stiffnesses[HeadYaw] = joints.stiffnesses[HeadPitch] = 0.8f;  // the head needs less
}
