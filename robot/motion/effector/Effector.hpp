// The output seam of the Motion thread (§6.3): where joint and LED commands go.
// Implementations: AgentEffector (libagent's shared block), NullEffector (drops them).
#pragma once

#include "types/ActionCommand.hpp"
#include "types/JointValues.hpp"

class Effector {
 public:
  virtual ~Effector() = default;
  virtual void actuate(const JointValues& joints, const ActionCommand::LED& leds) = 0;
};
