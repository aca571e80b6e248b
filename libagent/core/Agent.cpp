#include "core/Agent.hpp"

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <string>

#include "block/LayoutCheck.hpp"
#include "block/BlockClock.hpp"

namespace libagent {

namespace {
using namespace body;

// A command counts as "asking" only if it was computed from a recent frame: a runswift that was
// frozen (SIGSTOP, a debugger) and resumes first sends commands based on what it saw before.
constexpr std::uint64_t kRecentFrames = 5;

const AgentConfig& validated(const AgentConfig& c) {
  validate(c);
  return c;
}

bool isHead(std::size_t j) { return j == Joints::HeadYaw || j == Joints::HeadPitch; }
}  // namespace

Agent::Agent(Dcm& dcm, CommandRunner& runner, Speaker speaker, const AgentConfig& config, Logger logger)
    : dcm_(dcm),
      runner_(runner),
      speaker_(std::move(speaker)),
      logger_(std::move(logger)),
      config_(validated(config)),
      endpoint_(config_.names),
      gestures_(config_.clickIntervalCycles, config_.holdCycles),
      guard_(config_.cycleSeconds),
      hotJoints_(config_.hotJointC, config_.hotHysteresisC),
      battery_(config_.lowBattery, config_.batteryHysteresis, /*warnAbove=*/false) {
  lastHelloCount_ = endpoint_.hello().count;
  log(LogLevel::Info, "libagent: serving " + config_.names.shm + " / " + config_.names.sem +
                          " (block layout v" + std::to_string(agentblock::kLayoutVersion) + ", " +
                          std::to_string(sizeof(agentblock::Block)) + " bytes)");
}

Agent::~Agent() = default;

void Agent::log(LogLevel level, std::string_view line) const {
  if (logger_) {
    logger_(level, line);
    return;
  }
  const char* tag = level == LogLevel::Error ? "ERROR" : level == LogLevel::Warning ? "WARNING" : "INFO";
  std::fprintf(stderr, "%s %.*s\n", tag, static_cast<int>(line.size()), line.data());
}

void Agent::say(std::string_view text) {
  ++status_.counters.warningsSpoken;
  if (speaker_) speaker_(text);
}

// The DCM's callbacks must never throw into NaoQi: an error is counted, the first one logged.
void Agent::guarded(const char* what, void (Agent::*cycle)()) noexcept {
  try {
    (this->*cycle)();
  } catch (const std::exception& e) {
    ++status_.counters.internalErrors;
    if (!reportedInternalError_) log(LogLevel::Error, std::string("libagent: ") + what + ": " + e.what());
    reportedInternalError_ = true;
  } catch (...) {
    ++status_.counters.internalErrors;
  }
}

void Agent::runCommand(SystemCommand c, pid_t pid) {
  ++status_.counters.systemCommands;
  log(LogLevel::Info, "libagent: button: " + std::string(name(c)) +
                          (pid ? " (runswift pid " + std::to_string(pid) + ")" : std::string()));
  runner_.run(SystemRequest{c, pid});
}

// ---------------------------------------------------------------------------------------------
// Post-cycle (§3.1.1 atPostProcess): sensors in, buttons, warnings, publish, post.

void Agent::postCycle() noexcept { guarded("post-cycle", &Agent::post); }

void Agent::post() {
  dcm_.readSensors(sensors_);
  haveSensors_ = true;
  cycleTimeUs_ = dcm_.nowUs();
  ++status_.counters.cycles;

  const auto& s = sensors_.sensors;
  const bool chest = s[Sensors::ChestBoardButton] > 0.5f;
  const bool bumper = s[Sensors::LFootBumperLeft] > 0.5f || s[Sensors::LFootBumperRight] > 0.5f ||
                      s[Sensors::RFootBumperLeft] > 0.5f || s[Sensors::RFootBumperRight] > 0.5f;
  const Gesture g = gestures_.update(chest, bumper);
  if (g.kind != Gesture::None) handleGesture(g);

  hotJoints_.update(sensors_.jointTemperatures, [&](std::size_t j, float t) {
    log(LogLevel::Warning, "libagent: " + std::string(Joints::names[j]) + " at " + std::to_string(t) + " C");
    say(spokenJointName(j) + " is hot");
  });
  if (battery_.update(s[Sensors::BatteryCharge])) {
    log(LogLevel::Warning, "libagent: battery at " + std::to_string(s[Sensors::BatteryCharge]));
    say("battery low");
  }

  checkHello();

  agentblock::SensorFrame& f = endpoint_.sensorSlot();
  f.sensors = sensors_;
  f.timestampUs = cycleTimeUs_;
  f.sequence = ++sequence_;
  f.clickSequence = clickSequence_;
  f.lastClicks = lastClicks_;
  f.standingSequence = standingSequence_;
  f.agentMode = static_cast<std::uint8_t>(mode_);
  f.headLimp = headLimp_ ? 1 : 0;
  endpoint_.publishSensors();
  status_.sequence = sequence_;
}

void Agent::handleGesture(const Gesture& g) {
  if (g.kind == Gesture::Hold) {
    runCommand(g.bumper ? SystemCommand::FlashAll : SystemCommand::Halt);
    return;
  }
  switch (g.clicks) {
    case 2:
      if (g.bumper) {
        headLimp_ = !headLimp_;
        log(LogLevel::Info, headLimp_ ? "libagent: button: head limp" : "libagent: button: head stiff");
      } else {
        toggleStiffness();
      }
      break;
    case 3:
      if (g.bumper)
        runCommand(SystemCommand::RestartNaoqi);
      else if (endpoint_.runswiftAttached())
        stopRunswift();
      else
        runCommand(SystemCommand::StartRunswift);
      break;
    case 4:
      runCommand(g.bumper ? SystemCommand::FlashChestBoard : SystemCommand::RestartNetworking);
      break;
    default:  // §6.13: clicks libagent does not handle go to runswift, and only those
      ++clickSequence_;
      lastClicks_ = g.clicks;
      ++status_.counters.passedClicks;
      break;
  }
}

// Only ever a positive pid that holds the runswift lock on our block, and never libagent's own
// process (NaoQi): the header's ownerPid is written by whoever maps the block, so -1 ("kill -1":
// every process we may signal), 0 (our own process group) or a stranger's pid are refused.
void Agent::stopRunswift() {
  const pid_t claimed = endpoint_.ownerPid();
  const pid_t pid = endpoint_.lockHolderPid();
  if (pid <= 0 || pid == ::getpid()) {
    ++status_.counters.refusedSignals;
    log(LogLevel::Error, "libagent: button: not stopping runswift: the block names pid " +
                             std::to_string(claimed) +
                             (pid == ::getpid() && pid > 0 ? ", libagent's own process"
                                                           : ", which does not hold the runswift lock"));
    return;
  }
  runCommand(SystemCommand::StopRunswift, pid);
}

void Agent::toggleStiffness() {
  if (mode_ == AgentMode::Limp) {
    if (runswiftAsking()) {
      grant();
    } else {
      mode_ = AgentMode::NoContact;
      log(LogLevel::Info, "libagent: button: stiffness back, but no runswift is asking for control");
    }
  } else {
    mode_ = AgentMode::Limp;
    log(LogLevel::Info, "libagent: button: limp");
  }
}

void Agent::checkHello() {
  const agentblock::Hello h = endpoint_.hello();
  if (h.count == lastHelloCount_) return;
  lastHelloCount_ = h.count;
  const agentblock::LayoutId theirs{agentblock::kMagic, h.layoutVersion, h.blockSize};
  const auto forget = [&](std::int32_t pid) {
    for (auto& p : acceptedPids_)
      if (p == pid) p = 0;
  };
  if (auto why = agentblock::layoutMismatch(theirs, "runswift", "libagent")) {
    const std::string msg = "libagent: refusing runswift pid " + std::to_string(h.pid) + ": " + *why;
    log(LogLevel::Error, msg);
    ++status_.counters.refusedClients;
    std::snprintf(status_.lastRefusal.data(), status_.lastRefusal.size(), "%s", msg.c_str());
    forget(h.pid);
    say("runswift version mismatch");
    return;
  }
  forget(h.pid);
  acceptedPids_[nextAccepted_++ % acceptedPids_.size()] = h.pid;
  log(LogLevel::Info, "libagent: runswift pid " + std::to_string(h.pid) + " attaching");
}

bool Agent::accepted(std::int32_t pid) const {
  return pid != 0 && std::find(acceptedPids_.begin(), acceptedPids_.end(), pid) != acceptedPids_.end();
}

bool Agent::runswiftAsking() const {
  return lastRequestSequence_ != 0 && sequence_ - lastRequestSequence_ <= 1;
}

void Agent::grant() {
  mode_ = AgentMode::Runswift;
  skips_ = 0;
  ++standingSequence_;
  grantSequence_ = sequence_ + 1;  // the next frame published carries the standing event
  ++status_.counters.grants;
  log(LogLevel::Info, "libagent: control to runswift pid " + std::to_string(command_.writerPid));
}

void Agent::startSafetyStop() {
  ++status_.counters.safetySits;
  log(LogLevel::Warning, "libagent: runswift missed " + std::to_string(skips_) + " cycles: safety stop");
  say("lost contact");
  bool anyStiff = false;
  for (std::size_t j = 0; j < Joints::NUM; ++j)
    if (!isHead(j) && haveOutput_ && outStiffnesses_[j] > 0.05f) anyStiff = true;
  if (!anyStiff) {  // already limp (lying down, DEAD): nothing to sit down from
    mode_ = AgentMode::NoContact;
    return;
  }
  JointArray from{};
  for (std::size_t j = 0; j < Joints::NUM; ++j)
    from[j] = outStiffnesses_[j] > 0.0f ? outAngles_[j] : sensors_.jointAngles[j];
  SitConfig sc;
  sc.cycleSeconds = config_.cycleSeconds;
  sc.minSeconds = config_.sitMinSeconds;
  sc.velocityFraction = config_.sitVelocityFraction;
  sc.stiffness = config_.sitStiffness;
  sc.relaxSeconds = config_.relaxSeconds;
  sc.holdStiffness = config_.sitHoldStiffness;
  sit_.start(from, sc);
  mode_ = AgentMode::SafetySit;
}

void Agent::holdPose(JointArray& angles, JointArray& stiffnesses) const {
  for (std::size_t j = 0; j < Joints::NUM; ++j) {
    const bool stiff = haveOutput_ && outStiffnesses_[j] > 0.0f;
    angles[j] = stiff ? outAngles_[j] : sensors_.jointAngles[j];
    stiffnesses[j] = stiff ? outStiffnesses_[j] : 0.0f;
  }
}

// ---------------------------------------------------------------------------------------------
// Pre-cycle (§3.1.1 atPreProcess): runswift's newest command, or libagent's own, to the DCM.

void Agent::preCycle() noexcept { guarded("pre-cycle", &Agent::pre); }

void Agent::pre() {
  if (!haveSensors_) return;  // nothing measured yet: nothing safe to command
  checkHello();               // a runswift may have attached since the post-cycle

  bool fresh = false;
  if (const agentblock::CommandFrame* c = endpoint_.takeCommands()) {
    ++status_.counters.commandsTaken;
    if (accepted(c->writerPid)) {
      command_ = *c;
      haveCommand_ = true;
      fresh = true;
      const std::uint64_t now = agentblock::nowNs();
      status_.lastCommandLatencyNs = now > c->writtenNs ? now - c->writtenNs : 0;
      // basedOnSequence 0: written before reading any frame, so it cannot have seen "standing".
      if ((c->flags & agentblock::kRequestControl) && c->basedOnSequence != 0 &&
          c->basedOnSequence + kRecentFrames >= sequence_)
        lastRequestSequence_ = sequence_;
    } else {
      ++status_.counters.ignoredCommands;
    }
  }

  switch (mode_) {
    case AgentMode::Runswift:
      if (fresh) {
        skips_ = 0;
      } else {
        ++skips_;
        ++status_.counters.missedCycles;
      }
      if (skips_ >= config_.maxSkips) startSafetyStop();
      break;
    case AgentMode::NoContact:
    case AgentMode::SafetySit:
      if (runswiftAsking()) grant();
      break;
    case AgentMode::Limp:
      break;
  }

  JointArray angles{}, stiffnesses{};
  LedArray leds{};
  bool forwarded = false;
  bool sitFinished = false;
  switch (mode_) {
    case AgentMode::Runswift:
      if (haveCommand_ && command_.basedOnSequence >= grantSequence_) {
        angles = command_.joints.angles;
        stiffnesses = command_.joints.stiffnesses;
        fromCommand(command_.leds, leds);
        forwarded = true;
      } else {
        holdPose(angles, stiffnesses);  // until runswift has seen the standing event
      }
      break;
    case AgentMode::SafetySit:
      if (sit_.done()) {
        sit_.hold(angles, stiffnesses);  // sat: hips and ankle rolls held (SafetySit.hpp)
      } else {
        sit_.step(angles, stiffnesses);
        sitFinished = sit_.done();
      }
      break;
    case AgentMode::NoContact:
    case AgentMode::Limp:
      angles = sensors_.jointAngles;
      stiffnesses.fill(0.0f);
      break;
  }
  if (headLimp_) {
    stiffnesses[Joints::HeadYaw] = 0.0f;
    stiffnesses[Joints::HeadPitch] = 0.0f;
  }

  ActuatorFrame out;
  JointArray prevStiffness = outStiffnesses_;
  if (!haveOutput_) prevStiffness.fill(0.0f);
  guard_.apply(GuardInput{angles, stiffnesses}, outAngles_, prevStiffness, sensors_.jointAngles,
               out.angles, out.stiffnesses, status_.counters);

  showBattery(sensors_.sensors[Sensors::BatteryCharge], leds);
  showMode(mode_, sequence_, leds);
  if (headLimp_) showHeadLimp(leds);
  out.leds = leds;
  out.atUs = dcm_.nowUs();
  dcm_.actuate(out);

  outAngles_ = out.angles;
  outStiffnesses_ = out.stiffnesses;
  haveOutput_ = true;
  if (forwarded) ++status_.counters.commandsForwarded;
  if (sitFinished) {
    if (config_.sitHoldStiffness > 0) {
      log(LogLevel::Info, "libagent: safety sit done, holding the crouch (2 clicks: limp)");
    } else {
      mode_ = AgentMode::NoContact;
      log(LogLevel::Info, "libagent: safety sit done, limp");
    }
  }
}

bool Agent::waitForCommands(agentblock::Microseconds timeoutUs) noexcept {
  try {
    return endpoint_.waitForCommands(timeoutUs);
  } catch (...) {
    return false;
  }
}

AgentStatus Agent::status() const noexcept {
  AgentStatus s = status_;
  s.mode = mode_;
  s.headLimp = headLimp_;
  s.sitRelaxing = mode_ == AgentMode::SafetySit && sit_.relaxing();
  try {
    s.runswiftPid = endpoint_.runswiftAttached() ? endpoint_.lockHolderPidCached() : 0;
  } catch (...) {
    s.runswiftPid = 0;
  }
  return s;
}

}  // namespace libagent
