// DEAD (§6.3.1): every joint limp (stiffness 0), holding the measured angles so that the
// moment stiffness returns nothing jumps. It is also the safe generator that Motion runs when
// no other is configured.
#pragma once

#include "motion/generator/Generator.hpp"

class DeadGenerator : public Generator {
 public:
  JointValues makeJoints(const ActionCommand::All&, const SensorValues& sensors,
                         Odometry&) override {
    JointValues j;
    j.angles = sensors.jointAngles;
    j.stiffnesses.fill(0.0f);
    return j;
  }
  bool isActive() const override { return false; }  // can be left at any moment
  void stop() override {}
  void reset() override {}
};
