#include "motion/effector/AgentEffector.hpp"

#include <stdexcept>

AgentEffector::AgentEffector(std::shared_ptr<agentblock::AgentClient> client) : client_(std::move(client)) {
  if (!client_) throw std::invalid_argument("AgentEffector needs a connected AgentClient");
}

void AgentEffector::actuate(const JointValues& joints, const ActionCommand::LED& leds) {
  agentblock::CommandFrame& c = client_->commandSlot();
  c.joints = joints;
  c.leds = leds;
  client_->publishCommands();
}
