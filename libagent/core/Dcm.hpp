// The DCM as libagent's core sees it (§3.1.1): the one seam between the Agent and whatever
// runs the 10 ms hardware cycle. NaoQi's DCM (naoqi/NaoqiDcm.hpp), the simulator and the DCM
// test host (utils/dcmhost) implement it; the Agent never knows which.
//
// Call order each cycle, as NaoQi's DCM makes it (§3.1.1 atPreProcess / atPostProcess):
//   Agent::preCycle()   -> Dcm::actuate()      before the cycle: joint, stiffness, LED commands
//   (the DCM cycle: commands go to the motor boards, sensors come back)
//   Agent::postCycle()  -> Dcm::readSensors()  after the cycle: every sensor value
#pragma once

#include <array>

#include "types/SensorValues.hpp"
#include "types/body.hpp"
#include "block/BlockClock.hpp"

namespace libagent {

// One pre-cycle's actuator commands. Each value is to be reached at time `atUs` on the DCM's
// clock; the DCM interpolates from its current value (NaoQi "ClearAll" timed commands).
struct ActuatorFrame {
  std::array<float, body::Joints::NUM> angles{};       // rad, within body::Joints::limits
  std::array<float, body::Joints::NUM> stiffnesses{};  // 0 (limp) .. 1
  std::array<float, body::LEDs::NUM> leds{};           // 0 .. 1 per LED channel
  agentblock::Microseconds atUs = 0;
};

class Dcm {
 public:
  virtual ~Dcm() = default;
  // The DCM's clock, monotonic, in µs (on a robot: block/BlockClock.hpp; in the simulator:
  // simulated time). Frames are stamped with it.
  virtual agentblock::Microseconds nowUs() = 0;
  // Every sensor as the cycle that just ended left it (post-cycle).
  virtual void readSensors(SensorValues& out) = 0;
  // The commands for the coming cycle (pre-cycle). The Agent calls it once per pre-cycle, and
  // only after the first readSensors().
  virtual void actuate(const ActuatorFrame& frame) = 0;
};

}  // namespace libagent
