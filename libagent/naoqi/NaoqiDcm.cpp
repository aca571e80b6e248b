// NOT COMPILED HERE (no NaoQi SDK): see NaoqiDcm.hpp.
#include "naoqi/NaoqiDcm.hpp"

#include <algorithm>

#include "types/body.hpp"

namespace libagent {

namespace {
using namespace body;

// The DCM has two hip yaw-pitch actuators for one motor (§3.2, Appendix B): runswift's 21
// joints drive both from LHipYawPitch, so each joint alias has 22 entries, the last RHipYawPitch.
constexpr std::size_t kAliasJoints = Joints::NUM + 1;

std::string rHipYawPitch(const char* what) {
  return std::string("Device/SubDeviceList/RHipYawPitch/") + what + "/Actuator/Value";
}
}  // namespace

std::vector<std::string> sensorKeys() {
  std::vector<std::string> k;
  for (std::size_t j = 0; j < Joints::NUM; ++j) k.push_back(Joints::positionSensorKey(static_cast<Joints::JointCode>(j)));
  for (std::size_t j = 0; j < Joints::NUM; ++j)
    k.push_back("Device/SubDeviceList/" + std::string(Joints::names[j]) + "/Hardness/Actuator/Value");
  for (std::size_t j = 0; j < Joints::NUM; ++j) k.push_back(Joints::temperatureSensorKey(static_cast<Joints::JointCode>(j)));
  for (std::size_t j = 0; j < Joints::NUM; ++j) k.push_back(Joints::currentSensorKey(static_cast<Joints::JointCode>(j)));
  for (std::size_t i = 0; i < Sensors::NUM; ++i) k.emplace_back(Sensors::keys[i]);
  for (std::size_t e = 0; e < Sonar::ECHOES; ++e) k.push_back(Sonar::key(Sonar::Left, e));
  for (std::size_t e = 0; e < Sonar::ECHOES; ++e) k.push_back(Sonar::key(Sonar::Right, e));
  return k;
}

NaoqiDcm::NaoqiDcm(boost::shared_ptr<AL::ALBroker> broker)
    : dcm_(new AL::DCMProxy(broker)), memory_(new AL::ALMemoryFastAccess()) {
  const std::vector<std::string> keys = sensorKeys();
  memory_->ConnectToVariables(broker, keys, false);
  values_.resize(keys.size());

  std::vector<std::string> angles, stiffnesses;
  for (std::size_t j = 0; j < Joints::NUM; ++j) {
    angles.push_back(Joints::positionActuatorKey(static_cast<Joints::JointCode>(j)));
    stiffnesses.push_back(Joints::stiffnessActuatorKey(static_cast<Joints::JointCode>(j)));
  }
  angles.push_back(rHipYawPitch("Position"));
  stiffnesses.push_back(rHipYawPitch("Hardness"));
  const auto& ledKeys = LEDs::keys();
  createAlias("runswiftJointAngles", angles);
  createAlias("runswiftJointStiffnesses", stiffnesses);
  createAlias("runswiftLeds", std::vector<std::string>(ledKeys.begin(), ledKeys.end()));
  prepareCommand(angleCmd_, "runswiftJointAngles", kAliasJoints);
  prepareCommand(stiffnessCmd_, "runswiftJointStiffnesses", kAliasJoints);
  prepareCommand(ledCmd_, "runswiftLeds", LEDs::NUM);
}

void NaoqiDcm::createAlias(const std::string& name, const std::vector<std::string>& keys) {
  AL::ALValue alias;
  alias.arraySetSize(2);
  alias[0] = name;
  alias[1].arraySetSize(static_cast<int>(keys.size()));
  for (std::size_t i = 0; i < keys.size(); ++i) alias[1][static_cast<int>(i)] = keys[i];
  dcm_->createAlias(alias);
}

// [alias, "ClearAll", "time-separate", 0, [time], [[v0], [v1], ...]]
void NaoqiDcm::prepareCommand(AL::ALValue& cmd, const std::string& alias, std::size_t n) {
  cmd.arraySetSize(6);
  cmd[0] = alias;
  cmd[1] = std::string("ClearAll");
  cmd[2] = std::string("time-separate");
  cmd[3] = 0;
  cmd[4].arraySetSize(1);
  cmd[5].arraySetSize(static_cast<int>(n));
  for (std::size_t i = 0; i < n; ++i) cmd[5][static_cast<int>(i)].arraySetSize(1);
}

agentblock::Microseconds NaoqiDcm::nowUs() {
  // Frames are stamped on the one monotonic clock runswift uses (block/BlockClock.hpp); the DCM's own
  // time (ms since NaoQi started) is only used to time the actuator commands.
  return agentblock::nowUs();
}

void NaoqiDcm::readSensors(SensorValues& out) {
  memory_->GetValues(values_);
  std::size_t i = 0;
  for (auto& v : out.jointAngles) v = values_[i++];
  for (auto& v : out.jointStiffnesses) v = values_[i++];
  for (auto& v : out.jointTemperatures) v = values_[i++];
  for (auto& v : out.jointCurrents) v = values_[i++];
  for (auto& v : out.sensors) v = values_[i++];
  for (auto& v : out.sonar) v = values_[i++];
}

void NaoqiDcm::actuate(const ActuatorFrame& f) {
  // "Reach at the start of the coming cycle": the DCM's time now (the offset from our clock's
  // atUs is applied in ms, the DCM's resolution).
  const int offsetMs = static_cast<int>((f.atUs - agentblock::nowUs()) / 1000);
  const int t = dcm_->getTime(std::max(0, offsetMs));
  angleCmd_[4][0] = t;
  stiffnessCmd_[4][0] = t;
  for (std::size_t j = 0; j < Joints::NUM; ++j) {
    angleCmd_[5][static_cast<int>(j)][0] = f.angles[j];
    stiffnessCmd_[5][static_cast<int>(j)][0] = f.stiffnesses[j];
  }
  angleCmd_[5][static_cast<int>(Joints::NUM)][0] = f.angles[Joints::LHipYawPitch];
  stiffnessCmd_[5][static_cast<int>(Joints::NUM)][0] = f.stiffnesses[Joints::LHipYawPitch];
  dcm_->setAlias(angleCmd_);
  dcm_->setAlias(stiffnessCmd_);
  // LEDs change rarely; sending 83 values every 10 ms loads the chest board for nothing.
  const std::vector<float> leds(f.leds.begin(), f.leds.end());
  if (leds != lastLeds_) {
    ledCmd_[4][0] = t;
    for (std::size_t i = 0; i < LEDs::NUM; ++i) ledCmd_[5][static_cast<int>(i)][0] = f.leds[i];
    dcm_->setAlias(ledCmd_);
    lastLeds_ = leds;
  }
}

}  // namespace libagent
