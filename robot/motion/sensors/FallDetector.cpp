#include "motion/sensors/FallDetector.hpp"

#include <cmath>

namespace motion_sensors {

const char* postureName(Posture p) {
  switch (p) {
    case Posture::Upright: return "upright";
    case Posture::Falling: return "falling";
    case Posture::LyingFront: return "lying on its front";
    case Posture::LyingBack: return "lying on its back";
    case Posture::LyingSide: return "lying on its side";
  }
  return "?";
}

FallDetector::FallDetector(const FallDetectorConfig& c) : config_(c), imu_(c.imu) {}

void FallDetector::reset() {
  imu_.reset();
  posture_ = Posture::Upright;
  tiltedFor_ = lyingFor_ = lightFor_ = loadedFor_ = 0;
  pickedUp_ = false;
  weight_ = 0;
}

void FallDetector::update(const SensorValues& s) {
  const ImuReading& a = imu_.update(s);
  const float ax = std::abs(a.accX), ay = std::abs(a.accY);

  // Lying: gravity mostly along the torso's x (front/back) or y (side) axis.
  Posture lying = Posture::Upright;
  if (ax > config_.lyingAccMs2) lying = a.accX > 0 ? Posture::LyingFront : Posture::LyingBack;
  else if (ay > config_.lyingAccMs2) lying = Posture::LyingSide;
  const bool tilted = ax > config_.fallingAccMs2 || ay > config_.fallingAccMs2;

  if (lying != Posture::Upright) {
    lyingFor_ = (lying == posture_) ? lyingFor_ + 1 : 1;
    posture_ = lying;
    tiltedFor_ = 0;
  } else if (tilted) {
    lyingFor_ = 0;
    if (++tiltedFor_ >= config_.fallingCycles) posture_ = Posture::Falling;
  } else {
    // Back within the falling threshold: upright again (after a get-up, or a near miss).
    tiltedFor_ = lyingFor_ = 0;
    posture_ = Posture::Upright;
  }

  weight_ = s.totalFootWeight();
  if (weight_ < config_.pickupWeightKg) {
    loadedFor_ = 0;
    ++lightFor_;
  } else {
    lightFor_ = 0;
    ++loadedFor_;
  }
  if (posture_ != Posture::Upright) {
    pickedUp_ = false;  // §7.4: off the ground *and not fallen* is a pick-up
  } else if (!pickedUp_ && lightFor_ >= config_.pickupCycles) {
    pickedUp_ = true;
  } else if (pickedUp_ && loadedFor_ >= config_.groundCycles) {
    pickedUp_ = false;
  }
}

}  // namespace motion_sensors
