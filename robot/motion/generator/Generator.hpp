// A body-motion generator (§6.3.3): from the requested action and the sensors it produces the
// next cycle's joint commands, reports whether it is still active, and accumulates odometry.
#pragma once

#include "types/ActionCommand.hpp"
#include "types/JointValues.hpp"
#include "types/Odometry.hpp"
#include "types/SensorValues.hpp"

class Generator {
 public:
  virtual ~Generator() = default;
  virtual JointValues makeJoints(const ActionCommand::All& request, const SensorValues& sensors,
                                 Odometry& odometry) = 0;
  virtual bool isActive() const = 0;
  // Ask the generator to finish what it is doing (e.g. complete the step) and become inactive.
  virtual void stop() = 0;
  virtual void reset() = 0;
  // The action run in place of the request's, if this generator overrides it (the fall
  // guard's DEAD and get-ups, §7.4); NONE: the request's.
  virtual ActionCommand::Body::ActionType overriding() const { return ActionCommand::Body::NONE; }
};
