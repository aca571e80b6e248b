// libagent's Dcm over one robot of a SimWorld (issue 4, "The DCM, as NaoQi would run it"): the
// simulator hands one SimDcm per robot to the Agent it loads from libagent.so, exactly as the
// NaoQi glue hands it NaoqiDcm (§3.1.1). Pre-cycle commands go to SimWorld::command, post-cycle
// sensors come from SimWorld::sensors, and the clock is the simulation's.
#pragma once

#include <cstdint>

#include "SimWorld.hpp"
#include "core/Dcm.hpp"
#include "utils/time.hpp"

namespace sim {

class SimDcm final : public libagent::Dcm {
 public:
  SimDcm(SimWorld& world, int robot) : world_(world), robot_(robot) {}

  // The simulated DCM clock: the host sets it each cycle (world time plus the start-up cycles
  // before the world began to move; see Simulation.hpp).
  rstime::Microseconds nowUs() override { return nowUs_; }
  void setNowUs(rstime::Microseconds t) { nowUs_ = t; }

  void readSensors(SensorValues& out) override { out = world_.sensors(robot_); }
  // The frame's joints become the world's servo targets, reached at the frame's `atUs` as
  // NaoQi's DCM interpolates timed commands (a time not in the future: at once), after the
  // world's command latency (issue 16: SimConfig latency.command_ms; the sensor latency is
  // the world's too, so readSensors gets the frame sampled latency.sensor_ms ago).
  void actuate(const libagent::ActuatorFrame& frame) override;

  // While `frozen`, commands are remembered but not given to the world (the world is not being
  // stepped yet, and the robot stays as placed).
  void setFrozen(bool frozen) { frozen_ = frozen; }
  // A scenario's 'limp' event: from now on every joint goes to stiffness 0 whatever libagent
  // commands (a hardware failure, or the stiffness-0 half of "falls when stiffness goes to 0").
  void setLimp(bool limp) { limp_ = limp; }

  const libagent::ActuatorFrame& last() const { return last_; }
  std::uint64_t actuations() const { return actuations_; }

 private:
  SimWorld& world_;
  int robot_;
  rstime::Microseconds nowUs_ = 0;
  bool frozen_ = false, limp_ = false;
  libagent::ActuatorFrame last_{};
  std::uint64_t actuations_ = 0;
};

}  // namespace sim
