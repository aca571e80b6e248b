#include "motion/generator/FallGuardGenerator.hpp"

#include <algorithm>

#include "utils/llog.hpp"

using Body = ActionCommand::Body;
using motion_sensors::Posture;

FallGuardGenerator::FallGuardGenerator(std::unique_ptr<Generator> inner,
                                       const motion_sensors::FallDetectorConfig& config)
    : inner_(std::move(inner)), detector_(config) {}

void FallGuardGenerator::reset() {
  inner_->reset();
  detector_.reset();
  overriding_ = getup_ = Body::NONE;
  started_ = wasFallen_ = false;
  sinceGetup_ = 1000;
  uprightFor_ = kUprightCycles;
}

JointValues FallGuardGenerator::makeJoints(const ActionCommand::All& request,
                                           const SensorValues& sensors, Odometry& odometry) {
  detector_.update(sensors);
  const Posture p = detector_.posture();
  // Once fallen, the robot counts as fallen until it has been upright for a while: the filtered
  // accelerometer dips under the threshold for a cycle or two while a get-up moves the torso.
  uprightFor_ = p == Posture::Upright ? std::min(uprightFor_ + 1, kUprightCycles) : 0;
  const bool fallen = p != Posture::Upright || (wasFallen_ && uprightFor_ < kUprightCycles);
  if (fallen && !wasFallen_ && getup_ == Body::NONE) {
    ++falls_;
    llog(INFO) << "motion: " << motion_sensors::postureName(p);
  }
  wasFallen_ = fallen;

  if (getup_ != Body::NONE && started_ && !inner_->isActive()) {
    getup_ = Body::NONE;  // the script has played out; the sensors decide what comes next
    started_ = false;
    sinceGetup_ = 0;
  }
  if (sinceGetup_ < 1000) ++sinceGetup_;
  // Still lying after a get-up: limp for a while (the tree leaves the finished script for
  // DEAD, so the next try replays it from the start), then again.
  if (getup_ == Body::NONE && detector_.readyForGetup() && sinceGetup_ > kRetryCycles) {
    getup_ = p == Posture::LyingFront ? Body::GETUP_FRONT : Body::GETUP_BACK;
    started_ = false;
    ++getups_;
    llog(INFO) << "motion: " << motion_sensors::postureName(p) << ", getting up";
  }

  ActionCommand::All r = request;
  if (getup_ != Body::NONE) {
    overriding_ = getup_;
  } else if (fallen) {
    overriding_ = Body::DEAD;  // falling, or lying and not yet still
  } else {
    overriding_ = Body::NONE;
  }
  if (overriding_ != Body::NONE) r.body.actionType = overriding_;
  JointValues j = inner_->makeJoints(r, sensors, odometry);
  if (getup_ != Body::NONE) started_ = true;
  return j;
}
