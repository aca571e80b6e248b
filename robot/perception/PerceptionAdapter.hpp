// The Perception thread's module (§3.1.2): camera -> kinematics -> vision -> localisation ->
// behaviour, once per camera frame. The stages are added by their own issues; until then a
// cycle takes Motion's latest sensors and publishes the configured default ActionCommand
// (default.* options: "what Motion does while behaviour is not running", §3.5), so the two
// threads exchange data through the blackboard exactly as they will with the full pipeline.
#pragma once

#include "blackboard/Blackboard.hpp"
#include "thread/Module.hpp"
#include "types/ActionCommand.hpp"

class PerceptionAdapter : public Module {
 public:
  PerceptionAdapter(Blackboard& bb, const ActionCommand::Body& defaultBody);
  void tick() override;

 private:
  Blackboard& bb_;
  ActionCommand::Body defaultBody_;
  BehaviourBlackboard out_{};
  std::uint64_t lastMotionTicks_ = 0;
};
