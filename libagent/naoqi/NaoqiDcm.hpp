// libagent::Dcm on NaoQi 1.x (§3.1.1): sensors through ALMemory value pointers (one
// ALMemoryFastAccess over every key, read after each DCM cycle), actuators through three DCM
// aliases (joint positions, joint stiffnesses, LEDs) set with timed "ClearAll" commands.
//
// NOT COMPILED HERE: the NaoQi SDK is not available on the project's build machines, so this
// file has never been through a compiler. It is written against the NaoQi 1.x C++ API
// (ALModule, DCMProxy::createAlias/setAlias/getTime, ALMemoryFastAccess) as documented for that
// SDK; expect small fixes (header paths, ALPtr vs boost::shared_ptr) on the first real build.
#pragma once

#include <alcommon/albroker.h>
#include <almemoryfastaccess/almemoryfastaccess.h>
#include <alproxies/dcmproxy.h>
#include <alvalue/alvalue.h>

#include <boost/shared_ptr.hpp>
#include <string>
#include <vector>

#include "core/Dcm.hpp"

namespace libagent {

class NaoqiDcm final : public Dcm {
 public:
  explicit NaoqiDcm(boost::shared_ptr<AL::ALBroker> broker);

  agentblock::Microseconds nowUs() override;
  void readSensors(SensorValues& out) override;
  void actuate(const ActuatorFrame& frame) override;

 private:
  void createAlias(const std::string& name, const std::vector<std::string>& keys);
  void prepareCommand(AL::ALValue& cmd, const std::string& alias, std::size_t n);

  boost::shared_ptr<AL::DCMProxy> dcm_;
  boost::shared_ptr<AL::ALMemoryFastAccess> memory_;
  std::vector<float> values_;  // in the order of sensorKeys()
  // Pre-built setAlias commands: only the time and the values change each cycle.
  AL::ALValue angleCmd_, stiffnessCmd_, ledCmd_;
  int lastLedTime_ = 0;
  std::vector<float> lastLeds_;
};

// Every ALMemory key read each cycle, in the order NaoqiDcm::readSensors unpacks them.
std::vector<std::string> sensorKeys();

}  // namespace libagent
