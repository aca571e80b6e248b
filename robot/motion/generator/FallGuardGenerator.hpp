// FallGuardGenerator: the fall reactions of §7.4 (the 2010 SafetySkill), in Motion where the
// sensors arrive every 10 ms. It wraps the generator tree and overrides what behaviour asked:
//  - falling (the torso tilting past 0.75 g for 30 ms): DEAD, so the joints go limp and the
//    arms are not driven into the ground;
//  - lying on the front or back for 300 ms: GETUP_FRONT or GETUP_BACK (§6.11), which plays to
//    its end whatever the sensors say half-way; lying still after it, the get-up is tried again;
//  - lying on a side (§7.4: "in practice never happened" with the 2010 robots; in the realistic
//    simulator 2 of 10 tours ended with the robot lying on its side for good): GETUP_BACK, whose
//    roll over the right side leaves it face down from either side, then GETUP_FRONT;
// and passes the request through otherwise. The tree switches by priority (§6.3.3), so the
// get-up interrupts a walk at once and the next behaviour request waits until it is done.
#pragma once

#include <cstdint>
#include <memory>

#include "motion/generator/Generator.hpp"
#include "motion/sensors/FallDetector.hpp"

class FallGuardGenerator : public Generator {
 public:
  explicit FallGuardGenerator(std::unique_ptr<Generator> inner,
                              const motion_sensors::FallDetectorConfig& config = {});
  JointValues makeJoints(const ActionCommand::All& request, const SensorValues& sensors,
                         Odometry& odometry) override;
  bool isActive() const override { return inner_->isActive(); }
  void stop() override { inner_->stop(); }
  void reset() override;

  // What the guard made of the request on the last tick (NONE: passed through).
  ActionCommand::Body::ActionType overriding() const override { return overriding_; }
  const motion_sensors::FallDetector& detector() const { return detector_; }
  std::uint64_t falls() const { return falls_; }
  std::uint64_t getups() const { return getups_; }  // get-ups started

 private:
  std::unique_ptr<Generator> inner_;
  motion_sensors::FallDetector detector_;
  ActionCommand::Body::ActionType overriding_ = ActionCommand::Body::NONE;
  ActionCommand::Body::ActionType getup_ = ActionCommand::Body::NONE;  // running, if any
  static constexpr int kRetryCycles = 50;  // 0.5 s limp between two tries
  static constexpr int kUprightCycles = 20;  // 0.2 s upright before control returns
  int sinceGetup_ = 1000, uprightFor_ = kUprightCycles;
  bool started_ = false;  // the get-up has been handed to the tree
  bool wasFallen_ = false;
  std::uint64_t falls_ = 0, getups_ = 0;
};
