// The Effector of a robot and of the simulator (§6.3.4): writes the joint and LED commands into
// libagent's shared block "without any changes"; libagent takes the newest at its next
// pre-cycle. libagent, not this class, checks them (NaN, range, velocity).
#pragma once

#include <memory>

#include "block/AgentClient.hpp"
#include "motion/effector/Effector.hpp"

class AgentEffector final : public Effector {
 public:
  explicit AgentEffector(std::shared_ptr<agentblock::AgentClient> client);
  void actuate(const JointValues& joints, const ActionCommand::LED& leds) override;

 private:
  std::shared_ptr<agentblock::AgentClient> client_;
};
