// Fall and pick-up detection (§7.4, SafetySkill's rules, here in Motion where the sensors are):
//  - falling: the accelerometer's x or y magnitude passes 48 raw units, "~0.75 g" — the torso is
//    tilted by about 49 degrees and will not come back; the joints should go limp (DEAD);
//  - lying: the x magnitude passes 52 raw units (52/48 of 0.75 g = 0.81 g): the robot lies face
//    down (accX > 0: the Nao's accelerometer rises when it leans forward) or face up (accX < 0),
//    which selects the get-up; lying on a side (|accY| large, accX small) has no get-up in
//    the report ("in practice never happened"): the fall guard rolls it over (GETUP_BACK);
//  - picked up: less than 350 g on the 8 FSRs while not fallen: in a referee's hands.
// The raw thresholds are applied to the low-passed accelerometer (ImuFilter) and must hold for
// a few cycles, because a footfall or a push reads well over 1 g for one sample. The pick-up
// state has hysteresis in time both ways.
#pragma once

#include <cstdint>

#include "motion/sensors/ImuFilter.hpp"
#include "types/SensorValues.hpp"

namespace motion_sensors {

// The report's raw accelerometer unit: 48 of them are 0.75 g (§7.4), so 1 g = 64.
inline constexpr float RAW_ACC_PER_G = 48.0f / 0.75f;
inline constexpr float G = 9.80665f;
inline constexpr float rawAccToMs2(float raw) { return raw / RAW_ACC_PER_G * G; }

struct FallDetectorConfig {
  float fallingAccMs2 = rawAccToMs2(48);  // |accX| or |accY| beyond this: falling (§7.4)
  float lyingAccMs2 = rawAccToMs2(52);    // |accX| beyond this: lying on front/back (§7.4)
  int fallingCycles = 3;   // 30 ms above the falling threshold
  int lyingCycles = 30;    // 300 ms lying before a get-up: let it come to rest first
  float pickupWeightKg = 0.35f;  // §7.4: "if the weight exceeds 350 g, ... standing"
  int pickupCycles = 20;       // 200 ms light before "picked up" (a hop is shorter)
  int groundCycles = 20;       // 200 ms loaded before "back on the ground"
  ImuFilterConfig imu;
};

enum class Posture : std::uint8_t {
  Upright,     // on its feet (or held upright)
  Falling,     // tilting past the falling threshold
  LyingFront,  // face down: GETUP_FRONT
  LyingBack,   // face up: GETUP_BACK
  LyingSide,   // on a side: the back get-up's roll (FallGuardGenerator)
};
const char* postureName(Posture p);

class FallDetector {
 public:
  explicit FallDetector(const FallDetectorConfig& c = {});
  void update(const SensorValues& s);
  void reset();

  Posture posture() const { return posture_; }
  bool fallen() const { return posture_ != Posture::Upright; }
  // Lying for lyingCycles: time for the get-up (front, back, or the roll off a side).
  bool readyForGetup() const {
    return (posture_ == Posture::LyingFront || posture_ == Posture::LyingBack || posture_ == Posture::LyingSide) &&
           lyingFor_ >= config_.lyingCycles;
  }
  bool pickedUp() const { return pickedUp_; }  // light feet while not fallen
  bool onGround() const { return !pickedUp_; }
  const ImuReading& imu() const { return imu_.value(); }
  float totalFootWeightKg() const { return weight_; }

 private:
  FallDetectorConfig config_;
  ImuFilter imu_;
  Posture posture_ = Posture::Upright;
  int tiltedFor_ = 0, lyingFor_ = 0, lightFor_ = 0, loadedFor_ = 0;
  bool pickedUp_ = false;
  float weight_ = 0;
};

}  // namespace motion_sensors
