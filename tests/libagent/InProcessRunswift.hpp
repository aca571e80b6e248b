// runswift's side in the test process itself (AgentTouch + AgentEffector on one AgentClient),
// stepped in lockstep with a Fast DCM host: deterministic, no timing involved.
#pragma once

#include <memory>

#include "DcmHost.hpp"
#include "block/AgentClient.hpp"
#include "motion/effector/AgentEffector.hpp"
#include "motion/touch/AgentTouch.hpp"

namespace testsupport {

struct InProcessRunswift {
  explicit InProcessRunswift(const agentblock::BlockNames& names, bool requestControl = true)
      : client(connect(names, requestControl)), touch(client), effector(client) {}

  static std::shared_ptr<agentblock::AgentClient> connect(const agentblock::BlockNames& names, bool request) {
    agentblock::AgentClientConfig c;
    c.names = names;
    c.timeoutMs = 500;
    c.requestControl = request;
    return std::make_shared<agentblock::AgentClient>(c);
  }

  // After a host cycle: read its frame, answer with `joints` (and `leds`).
  TouchFrame step(const JointValues& joints, const ActionCommand::LED& leds = {}) {
    const TouchFrame f = touch.read();
    effector.actuate(joints, leds);
    return f;
  }

  // Runs the hand-over: returns once libagent forwards our commands (3 host cycles).
  void takeControl(dcmhost::DcmHost& host, const JointValues& hold) {
    host.cycle();
    step(hold);
    host.cycle();  // libagent grants; its next frame carries "standing"
    lastFrame = step(hold);
    host.cycle();  // our command, based on that frame, is forwarded
  }

  std::shared_ptr<agentblock::AgentClient> client;
  AgentTouch touch;
  AgentEffector effector;
  TouchFrame lastFrame;
};

// The measured pose of the host's robot with the given stiffness.
inline JointValues holdPose(dcmhost::DcmHost& host, float stiffness = 0.8f) {
  JointValues j;
  j.angles = host.sensors().jointAngles;
  j.stiffnesses.fill(stiffness);
  return j;
}

}  // namespace testsupport
