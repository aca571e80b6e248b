#include "ScriptedDcm.hpp"

namespace dcmhost {

void ScriptedDcm::actuate(const libagent::ActuatorFrame& frame) {
  ++actuations_;
  last_ = frame;
  haveLast_ = true;
  if (record_) recorded_.push_back({cycle_, frame});
  for (std::size_t j = 0; j < body::Joints::NUM; ++j) {
    sensors_.jointStiffnesses[j] = frame.stiffnesses[j];
    if (follow_ && frame.stiffnesses[j] > 0.0f) sensors_.jointAngles[j] = frame.angles[j];
  }
}

}  // namespace dcmhost
