// HeadGenerator (§6.3.3): drives HeadYaw and HeadPitch towards behaviour's request at the
// requested fraction of each joint's maximum speed. The DistributedGenerator lets it override
// the body generator's head joints unless that generator uses the head itself (get-ups).
#pragma once

#include "types/ActionCommand.hpp"
#include "types/JointValues.hpp"
#include "types/SensorValues.hpp"

class HeadGenerator {
 public:
  // Writes the head joints of `joints`.
  void apply(const ActionCommand::Head& request, const SensorValues& sensors, JointValues& joints);
  void reset() { started_ = false; }

 private:
  bool started_ = false;
  float yaw_ = 0, pitch_ = 0;  // the last commanded angles
};
