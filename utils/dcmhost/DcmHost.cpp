#include "DcmHost.hpp"

#include <cstdio>
#include <numbers>

namespace dcmhost {

DcmHost::DcmHost(DcmHostConfig config)
    : config_(std::move(config)),
      library_(config_.agentLibrary),
      dcm_(config_.followCommands, config_.record) {
  if (config_.periodUs <= 0) throw std::invalid_argument("DCM host period must be positive");
  speaker_ = [this](std::string_view text) { spoken_.emplace_back(text); };
  logger_ = [this](libagent::LogLevel level, std::string_view line) {
    log_.emplace_back(line);
    if (config_.echoLog || level == libagent::LogLevel::Error)
      std::fprintf(stderr, "%.*s\n", static_cast<int>(line.size()), line.data());
  };
  startUs_ = rstime::nowUs();
  dcm_.setTime(startUs_);
  standingRobot(dcm_.sensors());
  agent_ = library_.create(dcm_, runner_, speaker_, logger_, config_.agent);
}

DcmHost::~DcmHost() = default;

void DcmHost::cycle() {
  const auto k = static_cast<rstime::Microseconds>(cycle_);
  switch (config_.clock) {
    case HostClock::RealTime:
      rstime::sleepUntilUs(startUs_ + k * config_.periodUs);
      dcm_.setTime(rstime::nowUs());
      break;
    case HostClock::Lockstep:
      if (cycle_ > 0) agent_->waitForCommands(config_.lockstepTimeoutUs);
      dcm_.setTime(startUs_ + k * config_.periodUs);
      break;
    case HostClock::Fast:
      dcm_.setTime(startUs_ + k * config_.periodUs);
      break;
  }
  dcm_.setCycle(cycle_);
  agent_->preCycle();
  // (the DCM cycle: ScriptedDcm::actuate has moved the stiff joints already)
  if (config_.clock != HostClock::RealTime) dcm_.setTime(startUs_ + k * config_.periodUs + config_.periodUs / 2);
  agent_->postCycle();
  ++cycle_;
}

void DcmHost::run(std::uint64_t cycles, const std::function<void(DcmHost&)>& before) {
  for (std::uint64_t i = 0; i < cycles; ++i) {
    if (before) before(*this);
    cycle();
  }
}

void standingRobot(SensorValues& s) {
  using namespace body;
  constexpr float deg = std::numbers::pi_v<float> / 180.0f;
  s = SensorValues{};
  s.jointAngles[Joints::LShoulderPitch] = s.jointAngles[Joints::RShoulderPitch] = 90 * deg;
  s.jointAngles[Joints::LShoulderRoll] = 0.1f;
  s.jointAngles[Joints::RShoulderRoll] = -0.1f;
  s.jointAngles[Joints::LElbowRoll] = -0.1f;
  s.jointAngles[Joints::RElbowRoll] = 0.1f;
  s.jointAngles[Joints::LHipPitch] = s.jointAngles[Joints::RHipPitch] = -30 * deg;
  s.jointAngles[Joints::LKneePitch] = s.jointAngles[Joints::RKneePitch] = 60 * deg;
  s.jointAngles[Joints::LAnklePitch] = s.jointAngles[Joints::RAnklePitch] = -30 * deg;
  s.jointTemperatures.fill(35.0f);
  for (std::size_t i = Sensors::LFootFsrFrontLeft; i <= Sensors::RFootFsrRearRight; ++i) s.sensors[i] = 0.55f;
  s.sensors[Sensors::BatteryCharge] = 1.0f;
  s.sensors[Sensors::BatteryCurrent] = -1.0f;
  s.sonar.fill(Sonar::MAX_RANGE);
}

}  // namespace dcmhost
