// The DCM test host: runs libagent.so exactly as NaoQi would (dlopen, the C entry point, a
// pre-cycle, the DCM cycle, a post-cycle every 10 ms) with scripted sensor values, and records
// everything libagent did: each actuator frame, each system command, each sentence spoken and
// each log line. Tests use it in-process; `dcmhost` is the command-line front end; the
// simulator (issue 4) builds on it.
//
// Clocks:
//   RealTime  cycles paced to the wall clock (absolute deadlines), frames stamped with it
//   Lockstep  before each pre-cycle, wait (at most lockstepTimeoutUs) for runswift's command:
//             reproducible runs whatever the machine's load; a runswift that is gone still
//             times out, so libagent still sees missed cycles
//   Fast      no waiting at all (tests without a runswift process)
// Simulated time advances one period per cycle in Lockstep and Fast.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "LoadedAgent.hpp"
#include "ScriptedDcm.hpp"

namespace dcmhost {

enum class HostClock { RealTime, Lockstep, Fast };

struct DcmHostConfig {
  std::string agentLibrary;  // path to libagent.so
  libagent::AgentConfig agent;
  HostClock clock = HostClock::Fast;
  rstime::Microseconds periodUs = 10'000;
  rstime::Microseconds lockstepTimeoutUs = 20'000;
  bool followCommands = true;  // ideal servos: stiff joints read back their command
  bool record = true;          // keep every actuator frame
  bool echoLog = false;        // also print libagent's log lines on stderr
};

// Observes system commands instead of running them.
class RecordingRunner final : public libagent::CommandRunner {
 public:
  void run(const libagent::SystemRequest& r) override { requests.push_back(r); }
  std::vector<libagent::SystemRequest> requests;
};

class DcmHost {
 public:
  // Loads the library and creates one Agent; throws std::runtime_error with the reason.
  explicit DcmHost(DcmHostConfig config);
  ~DcmHost();

  // One DCM cycle: [pace or wait] preCycle, the DCM cycle (servos follow), postCycle.
  void cycle();
  // `cycles` cycles; `before` (if set) runs before each, e.g. to press buttons.
  void run(std::uint64_t cycles, const std::function<void(DcmHost&)>& before = {});

  // The values the next post-cycle reads (script them here).
  SensorValues& sensors() { return dcm_.sensors(); }
  ScriptedDcm& dcm() { return dcm_; }
  libagent::AgentStatus status() const { return agent_->status(); }
  libagent::AgentApi& agent() { return *agent_; }
  std::uint64_t cycles() const { return cycle_; }
  const DcmHostConfig& config() const { return config_; }
  // Lockstep: how long each cycle may wait for runswift (e.g. shorter once it is known dead).
  void setLockstepTimeout(rstime::Microseconds us) { config_.lockstepTimeoutUs = us; }
  const libagent::EntryPoints& entry() const { return library_.entry(); }

  const std::vector<RecordedFrame>& recorded() const { return dcm_.recorded(); }
  const std::vector<libagent::SystemRequest>& commands() const { return runner_.requests; }
  const std::vector<std::string>& spoken() const { return spoken_; }
  const std::vector<std::string>& logLines() const { return log_; }

 private:
  DcmHostConfig config_;
  AgentLibrary library_;
  ScriptedDcm dcm_;
  RecordingRunner runner_;
  std::vector<std::string> spoken_, log_;
  libagent::Speaker speaker_;
  libagent::Logger logger_;
  AgentLibrary::AgentPtr agent_;
  std::uint64_t cycle_ = 0;
  rstime::Microseconds startUs_ = 0;
};

// A plausible robot at rest for scripts to start from: the stand pose of the report's .pos
// example (§6.11: hips -30, knees 60, ankles -30 deg, arms down), 35 deg C joints, a full
// battery, nothing pressed, no sonar echo.
void standingRobot(SensorValues& s);

}  // namespace dcmhost
