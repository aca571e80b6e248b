// libagent's core (§3.1.1): the small, safe half of the system that keeps the robot safe
// whatever runswift does. It talks to an abstract Dcm, never to NaoQi, and holds no global
// state, so one process can host several Agents (the simulator hosts one per robot), each with
// its own block names.
//
// Each post-cycle it copies every sensor into the shared block and posts the semaphore; each
// pre-cycle it takes runswift's newest joint and LED commands and writes them to the DCM after
// CommandGuard's checks. Modes (AgentMode, shown on the chest LED):
//
//   NoContact --runswift attached, accepted and asking--> Runswift   ("control granted": the
//      ^                                                     |        next frame carries a new
//      |   SafetySit <--runswift missed agent.max_skips------+        standing event; commands
//      +-- (sit, then relax to limp)                                  are forwarded once they
//                                                                     are based on that frame)
//   any mode --2 clicks--> Limp --2 clicks--> Runswift if it is asking, else NoContact
//
// Buttons (§6.13, digest §1.3.2): 2 clicks toggle stiffness (with a foot bumper: the head only);
// 3 clicks start runswift or stop the attached one (with a bumper: restart NaoQi); 4 clicks
// restart networking (with a bumper: flash the chest board); holding > 3 s halts (with a bumper:
// flash all). Other click counts are passed to runswift. Ears show the battery; joints over
// 70 °C and a low battery are announced once per crossing.
//
// Threading: preCycle, postCycle and status are called from one thread (the DCM's).
#pragma once

#include <memory>
#include <optional>

#include "block/AgentEndpoint.hpp"
#include "core/AgentApi.hpp"
#include "core/AgentConfig.hpp"
#include "core/ButtonGestures.hpp"
#include "core/CommandGuard.hpp"
#include "core/CommandRunner.hpp"
#include "core/Dcm.hpp"
#include "core/LedDisplay.hpp"
#include "core/SafetySit.hpp"
#include "core/Warnings.hpp"

namespace libagent {

class Agent final : public AgentApi {
 public:
  // Creates the shared block and semaphore named in config.names. Throws std::invalid_argument
  // for a bad config and std::runtime_error when the block cannot be created.
  Agent(Dcm& dcm, CommandRunner& runner, Speaker speaker, const AgentConfig& config,
        Logger logger = {});
  ~Agent() override;

  void preCycle() noexcept override;
  void postCycle() noexcept override;
  bool waitForCommands(agentblock::Microseconds timeoutUs) noexcept override;
  AgentStatus status() const noexcept override;

 private:
  void post();
  void pre();
  void guarded(const char* what, void (Agent::*cycle)()) noexcept;
  void handleGesture(const Gesture& g);
  void toggleStiffness();
  void stopRunswift();
  void checkHello();
  bool runswiftAsking() const;
  bool accepted(std::int32_t pid) const;
  void grant();
  void startSafetyStop();
  void holdPose(JointArray& angles, JointArray& stiffnesses) const;
  void say(std::string_view text);
  void log(LogLevel level, std::string_view line) const;
  void runCommand(SystemCommand c, pid_t pid = 0);

  Dcm& dcm_;
  CommandRunner& runner_;
  Speaker speaker_;
  Logger logger_;
  AgentConfig config_;
  agentblock::AgentEndpoint endpoint_;
  ButtonGestures gestures_;
  CommandGuard guard_;
  SafetySit sit_;
  HotJoints hotJoints_;
  Hysteresis battery_;

  AgentMode mode_ = AgentMode::NoContact;
  bool headLimp_ = false;
  SensorValues sensors_{};
  bool haveSensors_ = false;
  std::uint64_t sequence_ = 0;          // published sensor frames
  agentblock::Microseconds cycleTimeUs_ = 0;

  // runswift
  agentblock::CommandFrame command_{};  // the newest accepted command frame
  bool haveCommand_ = false;
  int skips_ = 0;
  std::uint64_t lastRequestSequence_ = 0;  // sensor sequence at the newest asking command
  std::uint64_t grantSequence_ = 0;        // the frame that carried the newest standing event
  std::uint64_t standingSequence_ = 0;
  std::uint32_t lastHelloCount_ = 0;
  // Recent runswift pids whose hello matched our layout: only their commands are taken (a
  // second runswift's hello must not evict the attached one's, so several are remembered).
  std::array<std::int32_t, 8> acceptedPids_{};
  std::size_t nextAccepted_ = 0;
  std::uint64_t clickSequence_ = 0;
  std::uint8_t lastClicks_ = 0;

  // What was sent to the DCM last pre-cycle.
  JointArray outAngles_{}, outStiffnesses_{};
  bool haveOutput_ = false;

  AgentStatus status_{};
  bool reportedInternalError_ = false;
};

}  // namespace libagent
