// STAND and INITIAL (§6.3.1, §6.11): move from wherever the joints are to the STAND pose with
// a cosine ease, then hold it. The move takes at least `minDurationMs` and is slow enough that
// no joint exceeds `speedFraction` of its maximum velocity, so INITIAL (after stiffening) never
// slams a joint. REF_PICKUP uses the same generator at low stiffness (§6.8.1 step 17).
#pragma once

#include "motion/generator/Generator.hpp"

class StandGenerator : public Generator {
 public:
  StandGenerator(float minDurationMs, float speedFraction, float stiffness);
  JointValues makeJoints(const ActionCommand::All& request, const SensorValues& sensors,
                         Odometry& odometry) override;
  bool isActive() const override { return moving_; }  // stoppable once the pose is reached
  void stop() override {}
  void reset() override { started_ = false; }

 private:
  float minDurationMs_, speedFraction_, stiffness_;
  bool started_ = false, moving_ = false;
  float tMs_ = 0, durationMs_ = 0;
  std::array<float, body::Joints::NUM> from_{}, to_{};
};
