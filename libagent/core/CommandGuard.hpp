// The last line of defence between runswift and the motors (§3.1.1: libagent is kept simple so
// it does not hurt the robot). runswift's ClippedGenerator already clips angles and velocities
// to the manufacturer limits (§6.3.3); this guard makes sure that whatever runswift sends (a
// bug, a corrupt frame, a NaN from a diverged filter) never reaches the DCM unchecked:
//   - NaN angle or stiffness: dropped, the joint's previous command is held;
//   - angle outside body::Joints::limits: clamped into the range;
//   - angle step larger than maxVelocity x cycle from the previous command: clamped to it;
//   - stiffness above 1: clamped to 1; below 0 (JointValues: "leave unchanged"): previous held.
// A joint whose previous command was limp has no meaningful previous angle: its measured angle
// is the reference instead (where the motor actually is).
#pragma once

#include <array>

#include "core/AgentStatus.hpp"
#include "types/body.hpp"

namespace libagent {

using JointArray = std::array<float, body::Joints::NUM>;

struct GuardInput {
  const JointArray& angles;
  const JointArray& stiffnesses;
};

class CommandGuard {
 public:
  explicit CommandGuard(float cycleSeconds) : cycleSeconds_(cycleSeconds) {}

  // Checks `in` against the previous output (`prevAngles`, `prevStiffnesses`) and the measured
  // angles; writes the safe command to `outAngles`/`outStiffnesses` and counts what it changed.
  void apply(const GuardInput& in, const JointArray& prevAngles, const JointArray& prevStiffnesses,
             const JointArray& measured, JointArray& outAngles, JointArray& outStiffnesses,
             AgentCounters& counters) const;

  // The largest step a joint may take in one cycle (rad).
  float maxStep(std::size_t joint) const;

 private:
  float cycleSeconds_;
};

}  // namespace libagent
