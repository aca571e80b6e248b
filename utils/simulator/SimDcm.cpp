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
  world_.command(robot_, j);
}

}  // namespace sim
