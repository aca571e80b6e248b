#include "SimDcm.hpp"

namespace sim {

void SimDcm::actuate(const libagent::ActuatorFrame& frame) {
  last_ = frame;
  ++actuations_;
  if (frozen_) return;
  JointValues j;
  j.angles = frame.angles;
  j.stiffnesses = frame.stiffnesses;
  if (limp_) j.stiffnesses.fill(0.0f);
  // The frame's target time, from the DCM clock to the world's: libagent asks for "now" (reach
  // at once); a later time is interpolated to, as NaoQi's DCM does. The command latency
  // (SimConfig latency.command_ms) is the world's: SimRig's commands get the same.
  world_.command(robot_, j, world_.timeUs() + (frame.atUs - nowUs_));
}

}  // namespace sim
