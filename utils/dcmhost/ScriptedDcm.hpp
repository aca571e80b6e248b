// A DCM without hardware: sensor values are whatever a script or a test puts in sensors(), and
// every actuator frame libagent writes is recorded. With followCommands, a stiff joint's
// measured angle becomes its commanded angle after the cycle (an ideal servo), so a runswift
// driving the joints reads back the motion it commanded.
#pragma once

#include <cstdint>
#include <vector>

#include "core/Dcm.hpp"
#include "utils/time.hpp"

namespace dcmhost {

struct RecordedFrame {
  std::uint64_t cycle = 0;  // the host cycle whose pre-cycle wrote it (0-based)
  libagent::ActuatorFrame frame;
};

class ScriptedDcm final : public libagent::Dcm {
 public:
  explicit ScriptedDcm(bool followCommands = true, bool record = true)
      : follow_(followCommands), record_(record) {}

  rstime::Microseconds nowUs() override { return timeUs_; }
  void readSensors(SensorValues& out) override { out = sensors_; }
  void actuate(const libagent::ActuatorFrame& frame) override;

  SensorValues& sensors() { return sensors_; }
  void setTime(rstime::Microseconds t) { timeUs_ = t; }
  void setCycle(std::uint64_t c) { cycle_ = c; }
  const std::vector<RecordedFrame>& recorded() const { return recorded_; }
  const libagent::ActuatorFrame* last() const { return haveLast_ ? &last_ : nullptr; }
  std::uint64_t actuations() const { return actuations_; }

 private:
  bool follow_, record_;
  SensorValues sensors_{};
  rstime::Microseconds timeUs_ = 0;
  std::uint64_t cycle_ = 0;
  std::vector<RecordedFrame> recorded_;
  libagent::ActuatorFrame last_{};
  bool haveLast_ = false;
  std::uint64_t actuations_ = 0;
};

}  // namespace dcmhost
