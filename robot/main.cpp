// runswift (report §3.1.2): reads the options, starts the threads they enable under the
// thread watcher, and runs until SIGINT/SIGTERM (or debug.shutdowntime), then stops every
// thread cleanly and prints what each one did.
#include <signal.h>
#include <unistd.h>

#include <cstdio>
#include <functional>
#include <iostream>
#include <memory>
#include <optional>
#include <string_view>

#include "CoreOptions.hpp"
#include "blackboard/Blackboard.hpp"
#include "core/BuildInfo.hpp"  // libagent/core: commit and block layout (--version)
#include "gamecontroller/GameControllerConfig.hpp"
#include "gamecontroller/GameControllerReceiver.hpp"
#include "motion/MotionAdapter.hpp"
#include "motion/effector/AgentEffector.hpp"
#include "motion/effector/NullEffector.hpp"
#include "motion/generator/DistributedGenerator.hpp"
#include "motion/generator/PosFile.hpp"
#include "motion/touch/ClockedTouch.hpp"
#include "motion/touch/AgentTouch.hpp"
#include "motion/touch/FilteredTouch.hpp"
#include "motion/touch/NullTouch.hpp"
#include "motion/walk/WalkConfig.hpp"
#include "perception/PerceptionAdapter.hpp"
#include "perception/PerceptionStages.hpp"
#include "perception/behaviour/BehaviourConfig.hpp"
#include "perception/kinematics/KinematicsConfig.hpp"
#include "perception/localisation/LocalisationConfig.hpp"
#include "perception/vision/ColourTable.hpp"
#include "perception/vision/VisionConfig.hpp"
#include "perception/vision/camera/NaoCamera.hpp"
#include "perception/vision/camera/SimCamera.hpp"
#include "recording/ReplayTouch.hpp"
#include "receiver/TeamReceiver.hpp"
#include "recording/Recorder.hpp"
#include "recording/RecordingConfig.hpp"
#include "recording/RecordingTouch.hpp"
#include "recording/ReplayCamera.hpp"
#include "recording/ReplaySource.hpp"
#include "thread/ThreadWatcher.hpp"
#include "transmitter/OffNaoConfig.hpp"
#include "transmitter/OffNaoTransmitter.hpp"
#include "transmitter/TeamCommConfig.hpp"
#include "transmitter/TeamTransmitter.hpp"
#include "utils/Clock.hpp"
#include "utils/llog.hpp"
#include "utils/speech.hpp"
#include "utils/time.hpp"

namespace {

// The threads' tick budgets (ThreadSpec::period and expectedMax): a tick longer than its budget
// is logged and counted as an overrun (the watcher's wall time: the robot's CPU, §3.1.2).
// Motion: two DCM cycles of 10 ms (§3.1.1).
constexpr rstime::Microseconds kMotionBudgetUs = 20'000;
// Perception with a camera (clocked by its frames, 30 Hz per camera): about two frames.
constexpr rstime::Microseconds kPerceptionFrameBudgetUs = 70'000;
// Perception without a camera: a 30 Hz period on the injected clock, and as its budget.
constexpr rstime::Microseconds kPerceptionPeriodUs = 33'333;
// The network threads block ~100 ms a tick in their sockets (§3.4).
constexpr rstime::Microseconds kNetworkBudgetUs = 250'000;

// The Motion seams. The libagent connection is shared by Touch and Effector; a Motion module
// rebuilt after a crash reuses it (it holds the runswift lock). When libagent restarted (NaoQi
// or the simulator: its block is gone or replaced), Motion times out, and the rebuild attaches
// to the new block (issue 20); if another runswift got there first, this one shuts down, so a
// robot never has two.
class Seams {
 public:
  // `clock`, if given (motion.clock=dcm, or a replay), is moved to every sensor frame's stamp.
  // `recorder` gets every sensor frame (it records only while started); `replay` is Touch=Replay's
  // recording, `stop` the watcher's stop (what a replay's wait asks).
  Seams(const CoreConfig& c, const options::Loaded& l, std::shared_ptr<rstime::SensorClock> clock,
        std::shared_ptr<recording::Recorder> recorder, std::shared_ptr<recording::ReplaySource> replay,
        std::function<bool()> stop)
      : config_(c), clock_(std::move(clock)), recorder_(std::move(recorder)), replay_(std::move(replay)),
        stop_(std::move(stop)) {
    if (c.touch == "Agent" || c.effector == "Agent") {
      agentConfig_ = agentConnectionConfig(l.values);
      agent_ = std::make_shared<agentblock::AgentClient>(*agentConfig_);
    }
  }
  // Called before each Motion module is built (the watcher's factory, one thread).
  void reconnectIfReplaced() {
    if (!agentConfig_ || (agent_ && !agent_->replaced())) return;
    if (agent_) {
      llog(WARNING) << "libagent's block " << agentConfig_->names.shm
                    << " is gone or replaced (libagent restarted): attaching to the new one";
      agent_.reset();
    }
    try {
      agent_ = std::make_shared<agentblock::AgentClient>(*agentConfig_);
    } catch (const agentblock::AgentBusy& e) {
      llog(ERROR) << e.what() << ": this runswift is not needed any more, shutting down";
      SAY("another runswift has the robot");
      ::kill(::getpid(), SIGTERM);  // main's wait takes it: the normal shutdown
      throw;
    }
    llog(INFO) << "attached to libagent's new block " << agentConfig_->names.shm;
    SAY("libagent reconnected");
  }
  std::unique_ptr<Touch> touch() const {
    std::unique_ptr<Touch> t;
    if (config_.touch == "Null")
      t = std::make_unique<NullTouch>();
    else if (config_.touch == "Replay")
      t = std::make_unique<ReplayTouch>(replay_, stop_);
    else if (config_.touch == "Agent")
      t = std::make_unique<AgentTouch>(agent_);
    else  // coreConfig() allows only those three: a new one must be added here, not run as Agent
      throw std::logic_error("motion.touch: no Touch seam '" + config_.touch + "'");
    if (recorder_) t = std::make_unique<recording::RecordingTouch>(std::move(t), recorder_);  // raw, unfiltered
    if (clock_) t = std::make_unique<ClockedTouch>(std::move(t), clock_);
    return std::make_unique<FilteredTouch>(std::move(t));  // §6.16 sonar filter
  }
  std::unique_ptr<Effector> effector() const {
    if (config_.effector == "Null") return std::make_unique<NullEffector>();
    if (config_.effector == "Agent") return std::make_unique<AgentEffector>(agent_);
    throw std::logic_error("motion.effector: no Effector seam '" + config_.effector + "'");
  }

 private:
  const CoreConfig& config_;
  std::optional<agentblock::AgentClientConfig> agentConfig_;
  std::shared_ptr<agentblock::AgentClient> agent_;
  std::shared_ptr<rstime::SensorClock> clock_;
  std::shared_ptr<recording::Recorder> recorder_;
  std::shared_ptr<recording::ReplaySource> replay_;
  std::function<bool()> stop_;
};

void printThreadTable(const std::vector<ThreadStats>& stats, double seconds) {
  std::printf("runswift ran for %.2f s\n", seconds);
  std::printf("  %-14s %8s %10s %10s %9s %10s %8s\n", "thread", "ticks", "rate/Hz", "mean/us",
              "max/us", "overruns", "restarts");
  for (const ThreadStats& s : stats) {
    const double mean = s.ticks ? static_cast<double>(s.totalTickUs) / s.ticks : 0.0;
    std::printf("  %-14s %8llu %10.1f %10.1f %9lld %10llu %8llu\n", s.name.c_str(),
                static_cast<unsigned long long>(s.ticks), seconds > 0 ? s.ticks / seconds : 0.0,
                mean, static_cast<long long>(s.maxTickUs),
                static_cast<unsigned long long>(s.overruns),
                static_cast<unsigned long long>(s.exceptions + s.crashes));
  }
}

// --version (issue 19): the commit, whether the tree was dirty and the shared block's layout,
// which libagent's build info and nao_sync compare (libagent/core/BuildInfo.hpp).
bool printVersionIfAsked(int argc, char** argv) {
  for (int i = 1; i < argc; ++i) {
    if (std::string_view(argv[i]) == "--version") {
      std::cout << "runswift " << buildinfo::commit() << ", " << buildinfo::layoutStamp()
#if defined(__x86_64__)
                << ", x86_64"
#elif defined(__i386__) && !defined(__SSE2__)
                << ", i386 without SSE2 (the Nao's Geode)"
#elif defined(__i386__)
                << ", i386"
#endif
                << '\n';
      return true;
    }
  }
  return false;
}

// Every subsystem's options, read once at start.
struct Configs {
  CoreConfig core;
  kinematics::KinematicsConfig kinematics;
  walk::WalkConfig walk;
  vision::VisionConfig vision;
  loc::LocalisationConfig localisation;
  behaviour::BehaviourConfig behaviour;
  gc::GameControllerConfig gameController;
  teamcomm::TeamCommConfig teamComm;
  recording::RecordingConfig recording;
  offnao::OffNaoConfig offNao;
  std::string offsetsFile;  // where Off-Nao's camera offsets are saved ("" never): CameraCalibration.hpp
  options::Loaded loaded;

  bool replays() const { return vision.camera == "replay" || core.touch == "Replay"; }
};

// Files, then the command line (§3.5). Returns the exit code if runswift should stop here
// (--help: 0; a bad option: 2, its message on stderr naming the key), else nothing.
std::optional<int> loadConfigs(int argc, char** argv, Configs& c) {
  options::po::options_description desc("runswift options (files: runswift.cfg < <robot>.cfg < command line)");
  options::addGeneralOptions(desc);
  addCoreOptions(desc);
  addAgentConnectionOptions(desc);
  kinematics::addKinematicsOptions(desc);
  walk::addWalkOptions(desc);
  vision::addVisionOptions(desc);
  loc::addLocalisationOptions(desc);
  behaviour::addBehaviourOptions(desc);
  gc::addGameControllerOptions(desc);
  teamcomm::addTeamCommOptions(desc);
  recording::addRecordingOptions(desc);
  offnao::addOffNaoOptions(desc);
  try {
    options::LoadSettings settings;
    settings.aliases = {{"touch", "motion.touch"}, {"effector", "motion.effector"},
                        {"camera", "vision.camera"}, {"log", "debug.log"},
                        {"logpath", "debug.logpath"}, {"shutdowntime", "debug.shutdowntime"}};
    c.loaded = options::load(argc, argv, desc, settings);
    if (c.loaded.helpRequested) {
      std::cout << desc << "\nShorthands on the command line:";
      for (const auto& [alias, key] : settings.aliases) std::cout << "  --" << alias << " = --" << key;
      std::cout << '\n';
      return 0;
    }
    const options::Loaded& l = c.loaded;
    c.core = coreConfig(l);
    c.kinematics = kinematics::kinematicsConfig(l.values);
    c.offsetsFile = kinematics::applySavedOffsets(l, c.kinematics);  // a calibration Off-Nao saved (§4.7)
    c.walk = walk::walkConfig(l.values);
    c.vision = vision::visionConfig(l.values);
    c.localisation = loc::localisationConfig(l.values);
    c.behaviour = behaviour::behaviourConfig(l.values);
    c.gameController = gc::gameControllerConfig(l.values);
    c.teamComm = teamcomm::teamCommConfig(l.values);
    c.recording = recording::recordingConfig(l.values);
    c.offNao = offnao::offNaoConfig(l.values);
    checkPerceptionStageNames(c.core.perceptionOff);
    if (c.replays() && c.recording.replayPath.empty())
      throw options::Error("vision.camera=replay and motion.touch=Replay play replay.path, which is not set");
  } catch (const std::invalid_argument& e) {  // a subsystem's validation names its key
    std::cerr << "runswift: " << e.what() << '\n';
    return 2;
  } catch (const options::Error& e) {
    std::cerr << "runswift: " << e.what() << '\n';
    return 2;
  }
  return std::nullopt;
}

void startLogging(const Configs& c) {
  rslog::configure({c.core.logLevel, c.core.logPath == "-" ? std::string() : c.core.logPath, true,
                    c.core.logMaxBytes});
  speech::configure(c.core.speech);
  llog(INFO) << "runswift starting as " << (c.loaded.robotName.empty() ? "?" : c.loaded.robotName)
             << ", player " << c.core.playerNumber << " of team " << c.core.teamNumber;
  for (const std::string& f : c.loaded.filesRead) llog(INFO) << "config file: " << f;
  if (!c.behaviour.note.empty()) llog(INFO) << c.behaviour.note;
  for (const std::string& note : c.loaded.notes) {  // worth seeing even with logging off
    llog(WARNING) << note;
    std::cerr << "runswift: " << note << '\n';
  }
}

// One run of runswift: the blackboard, the clock and the seams the threads share, which outlive
// the watcher's threads; main starts the threads, waits and prints what they did.
class Runswift {
 public:
  explicit Runswift(const Configs& c)
      : c_(c), recorder_(std::make_shared<recording::Recorder>(c.recording, c.loaded.robotName)) {
    // One clock, injected (utils/Clock.hpp): the modules' data times; Motion moves a dcm clock.
    // A replay's Touch moves it to the recorded stamps: the recording's clock (issue 18).
    if (c.core.clockSource == "dcm" || c.core.touch == "Replay")
      clock_ = sensorClock_ = std::make_shared<rstime::SensorClock>();
    clockStarted_ = clock_->nowUs();
    // Recording (issue 18): always there, so an Off-Nao command can start it; record.path starts it now.
    taps_->add(recorder_);
    if (c.core.offnaoTransmitter) taps_->add(offNaoFrames_);
    // The Off-Nao remote control: the transmitter drives it, Perception applies it (steer()).
    if (c.core.offnaoTransmitter && c.core.perception) remoteControl_ = std::make_shared<offnao::RemoteControl>();
    taps_->add(remoteControl_);
    // Camera offsets sent from Off-Nao (§4.7): the transmitter hands them in, Perception's
    // kinematics takes them, kinematics.offsetsfile keeps them.
    calibration_ = std::make_shared<kinematics::CameraCalibration>(kinematics::offsetsOf(c.kinematics), c.offsetsFile,
                                                                    c.loaded.robotName);
  }

  // Every thread starts here, so debug.crash reaches whichever it names.
  void startThread(ThreadWatcher& watcher, ThreadSpec spec) {
    if (const auto it = c_.core.crash.find(spec.name); it != c_.core.crash.end()) spec.inject = it->second;
    // The network threads live inside Boost.Asio: after a crash they go on on a fresh
    // thread (ThreadWatcher.hpp says why and what that guarantees).
    spec.freshThreadAfterCrash = spec.name == "gamecontroller" || spec.name == "naotransmitter" ||
                                 spec.name == "naoreceiver" || spec.name == "offnaotransmitter";
    // The blackboard sections those threads write, which the fresh thread takes over.
    if (spec.name == "gamecontroller") spec.handOver = [this] { blackboard_.game.releaseWriter(); };
    if (spec.name == "naoreceiver") spec.handOver = [this] { blackboard_.team.releaseWriter(); };
    watcher.start(std::move(spec));
  }

  // The replay (if any), the recording, Motion and Perception. Throws what a bad setting gives
  // (options::Error, PosFileError, RecordingError, CameraError: std::runtime_error).
  void startCore(ThreadWatcher& watcher) {
    if (c_.replays()) openReplay();
    if (!c_.recording.path.empty()) recorder_->start();  // after the replay opened: no empty file if it did not
    if (c_.core.motion) startMotion(watcher);
    if (c_.core.perception) startPerception(watcher);
  }

  // The network threads (§3.4) block in their sockets for at most ~100 ms a tick. A port
  // that cannot be bound is an exception in the factory: logged, and retried with back-off.
  void startNetwork(ThreadWatcher& watcher) {
    Blackboard& bb = blackboard_;
    const rstime::Clock& clock = *clock_;
    if (c_.core.gameController)
      startThread(watcher, {"gamecontroller",
                            [this, &bb, &clock] {
                              return std::make_unique<gc::GameControllerReceiver>(c_.gameController, bb.game,
                                                                                  &bb.buttons, &bb.own, clock);
                            },
                            0, kNetworkBudgetUs, 0});
    if (c_.core.naoTransmitter)
      startThread(watcher, {"naotransmitter",
                            [this, &bb, &clock] {
                              return std::make_unique<teamcomm::TeamTransmitter>(c_.teamComm, bb.own, &bb.game, clock);
                            },
                            0, kNetworkBudgetUs, 0});
    if (c_.core.naoReceiver)
      startThread(watcher, {"naoreceiver",
                            [this, &bb, &clock] {
                              return std::make_unique<teamcomm::TeamReceiver>(c_.teamComm, bb.team, clock);
                            },
                            0, kNetworkBudgetUs, 0});
    if (c_.core.offnaoTransmitter)  // §3.4.3: the desktop tool's stream and commands (issue 18)
      startThread(watcher, {"offnaotransmitter",
                            [this, &bb] {
                              return std::make_unique<offnao::OffNaoTransmitter>(
                                  c_.offNao, bb, offNaoFrames_, recorder_, offNaoStats_, c_.loaded.robotName,
                                  remoteControl_, camera_, c_.core.perception ? calibration_ : nullptr);
                            },
                            0, kNetworkBudgetUs, 0});
  }

  // Called when the threads have stopped: a simulator's clock goes on while they stop.
  void markClockStopped() { clockStopped_ = clock_->nowUs(); }
  void stopRecording() { recorder_->stop(); }
  void printSummary() const;

 private:
  void openReplay() {
    recording::ReplaySource::Settings rs;
    rs.path = c_.recording.replayPath;
    rs.realTime = c_.recording.replayRealTime;
    rs.sensors = c_.core.touch == "Replay" && c_.core.motion;
    rs.frames = c_.vision.camera == "replay" && c_.core.perception;
    rs.inputs = rs.frames && c_.recording.replayTeamAndGame;
    rs.onEnd = [] { ::kill(::getpid(), SIGTERM); };  // main's wait takes it: the normal shutdown
    replay_ = std::make_shared<recording::ReplaySource>(rs);
    llog(INFO) << "replaying " << rs.path << (rs.realTime ? " at its pace" : " as fast as it goes");
  }

  void startMotion(ThreadWatcher& watcher) {
    // Connect and load once up front, so a missing libagent or a bad script fails at
    // start with a clear message, not inside a thread.
    seams_ = std::make_unique<Seams>(c_.core, c_.loaded, sensorClock_, recorder_, replay_,
                                     [&watcher] { return watcher.stopRequested(); });
    makeStandardGenerators(c_.core.posPath, c_.walk);
    if (!c_.core.logMotion) llog(INFO) << "Motion thread logs errors only (debug.log.motion=false)";
    Blackboard& bb = blackboard_;
    startThread(watcher, {"motion",
                          [this, &bb] {
                            seams_->reconnectIfReplaced();
                            return std::make_unique<MotionAdapter>(bb.behaviour, bb.motion, bb.buttons, seams_->touch(),
                                                                   makeStandardGenerators(c_.core.posPath, c_.walk),
                                                                   seams_->effector());
                          },
                          0, kMotionBudgetUs, c_.core.motionPriority,
                          c_.core.logMotion ? rslog::Level::DEBUG3 : rslog::Level::ERROR});
  }

  // The Camera seam (vision.camera): nao (V4L2), sim (the simulator's rendered frames), perfect
  // (its detections from ground truth, issue 15), replay (a recording's frames) or none.
  void openCamera(ThreadWatcher& watcher) {
    const vision::VisionConfig& v = c_.vision;
    const auto stop = [&watcher] { return watcher.stopRequested(); };
    if (v.camera == "nao" || v.camera == "sim" || v.camera == "replay")
      colourTable_ = std::make_shared<const vision::ColourTable>(vision::ColourTable::load(v.colourTable));
    if (v.camera == "replay")
      camera_ = std::make_shared<recording::ReplayCamera>(replay_, stop);
    else if (v.camera == "sim")
      camera_ = std::make_shared<vision::SimCamera>(v.simShmName, v.simTimeoutMs, stop);
    else if (v.camera == "perfect")
      camera_ = std::make_shared<vision::SimCamera>(v.simShmName, v.simTimeoutMs, stop, true);
    else if (v.camera == "nao")
      camera_ = std::make_shared<vision::NaoCamera>(v.topDevice, v.bottomDevice, v.settings);
    else if (v.camera != "none")  // visionConfig() allows only those: a new one must be added here
      throw std::logic_error("vision.camera: no Camera seam '" + v.camera + "'");
  }

  void startPerception(ThreadWatcher& watcher) {
    openCamera(watcher);
    Blackboard& bb = blackboard_;
    // With a camera its frames clock the thread; without, a 30 Hz period of the injected clock does.
    ThreadSpec perception{"perception",
                          [this, &bb] {
                            PerceptionStageSettings s;
                            s.kinematics = c_.kinematics;
                            s.calibration = calibration_;
                            s.colourTable = camera_ ? colourTable_ : nullptr;  // no camera: no pixel vision
                            s.visionParams = c_.vision.params;
                            s.localisation = c_.localisation;
                            s.behaviour = behaviour::StageSettings{c_.behaviour.enabled, c_.behaviour,
                                                                   c_.core.playerNumber, c_.core.teamNumber};
                            s.defaultBody = c_.core.defaultBody;
                            s.tap = taps_;
                            if (replay_ && c_.vision.camera == "replay" && c_.recording.replayTeamAndGame)
                              s.recordedInputs = replay_;
                            s.off = c_.core.perceptionOff;
                            return std::make_unique<PerceptionAdapter>(bb.motion, camera_,
                                                                       makePerceptionStages(bb, *clock_, s));
                          },
                          camera_ ? 0 : kPerceptionPeriodUs, camera_ ? kPerceptionFrameBudgetUs : kPerceptionPeriodUs,
                          0};
    perception.clock = clock_;
    startThread(watcher, std::move(perception));
  }

  void printRecordingAndStreams() const;
  void printClockAndGame() const;

  const Configs& c_;
  Blackboard blackboard_;
  std::shared_ptr<const rstime::Clock> clock_ = std::make_shared<const rstime::MonotonicClock>();
  std::shared_ptr<rstime::SensorClock> sensorClock_;  // clock_ when it is a dcm or replay clock
  rstime::Microseconds clockStarted_ = 0, clockStopped_ = 0;
  std::shared_ptr<recording::Recorder> recorder_;
  std::shared_ptr<recording::ReplaySource> replay_;
  std::shared_ptr<recording::TapList> taps_ = std::make_shared<recording::TapList>();
  std::shared_ptr<offnao::OffNaoFrameSlot> offNaoFrames_ = std::make_shared<offnao::OffNaoFrameSlot>();
  std::shared_ptr<offnao::OffNaoStats> offNaoStats_ = std::make_shared<offnao::OffNaoStats>();
  std::shared_ptr<offnao::RemoteControl> remoteControl_;  // null without Off-Nao or Perception
  std::shared_ptr<kinematics::CameraCalibration> calibration_;
  std::unique_ptr<Seams> seams_;
  std::shared_ptr<vision::Camera> camera_;
  std::shared_ptr<const vision::ColourTable> colourTable_;
};

void Runswift::printRecordingAndStreams() const {
  if (const recording::RecorderStats r = recorder_->stats(); !r.path.empty())
    std::printf("  recording: %s, %llu records (%llu camera frames), %llu bytes in %llu files (%llu old ones "
                "deleted); %llu dropped (queue full), %llu over the size cap%s%s\n",
                r.path.c_str(), static_cast<unsigned long long>(r.records), static_cast<unsigned long long>(r.frames),
                static_cast<unsigned long long>(r.bytes), static_cast<unsigned long long>(r.files),
                static_cast<unsigned long long>(r.deleted), static_cast<unsigned long long>(r.dropped),
                static_cast<unsigned long long>(r.capped), r.error.empty() ? "" : "; stopped: ", r.error.c_str());
  if (c_.core.offnaoTransmitter) {
    const offnao::OffNaoStats& o = *offNaoStats_;
    std::string refused;
    for (std::size_t i = 0; i < offnao::kRejectionCount; ++i)
      if (const std::uint64_t n = o.refused[i].load())
        refused += std::string(refused.empty() ? " (" : ", ") + std::string(offnao::name(static_cast<offnao::Rejection>(i))) +
                   " " + std::to_string(n);
    if (!refused.empty()) refused += ")";
    std::printf("  offnao: %llu clients, %llu messages sent (%llu bytes), %llu dropped for slow clients, %llu frames "
                "Perception could not hand over, %llu commands; %llu refused%s\n",
                static_cast<unsigned long long>(o.connections.load()), static_cast<unsigned long long>(o.messagesOut.load()),
                static_cast<unsigned long long>(o.bytesOut.load()), static_cast<unsigned long long>(o.dropped.load()),
                static_cast<unsigned long long>(offNaoFrames_->busy()), static_cast<unsigned long long>(o.commands.load()),
                static_cast<unsigned long long>(o.refusedTotal()), refused.c_str());
    if (remoteControl_ && remoteControl_->received() > 0)
      std::printf("  remote control: %llu commands, %llu cycles driven, %llu stood (a command lapsed), %llu ended "
                  "by the game\n",
                  static_cast<unsigned long long>(remoteControl_->received()),
                  static_cast<unsigned long long>(remoteControl_->steered()),
                  static_cast<unsigned long long>(remoteControl_->lapsed()),
                  static_cast<unsigned long long>(remoteControl_->endedByGame()));
  }
  if (replay_) {
    const recording::ReplaySource::Stats r = replay_->stats();
    std::printf("  replay: %s, %llu sensor frames and %llu camera frames played%s%s\n", replay_->path().c_str(),
                static_cast<unsigned long long>(r.sensors), static_cast<unsigned long long>(r.frames),
                r.ended ? "; " : "", r.endReason.c_str());
    if (c_.recording.replayTeamAndGame && r.frames > 0)
      std::printf("  replay: %llu of the frames came with their recorded team and game\n",
                  static_cast<unsigned long long>(r.inputs));
  }
}

void Runswift::printClockAndGame() const {
  const MotionBlackboard m = blackboard_.motion.read();
  const BehaviourBlackboard b = blackboard_.behaviour.read();
  std::printf("  blackboard: motion published %llu sensor frames (%llu DCM cycles missed), "
              "perception published %llu action commands\n",
              static_cast<unsigned long long>(m.ticks),
              static_cast<unsigned long long>(m.missedFrames),
              static_cast<unsigned long long>(b.cycles));
  // Rates on the injected clock: in the simulator (motion.clock=dcm) simulated seconds, up to
  // the shutdown signal; the "ran for" and rate/Hz above are wall time.
  // With a dcm clock and no camera, from Perception's first tick (the simulation does not wait
  // for runswift's start-up: it may be some way on by then), else from the first sensor frame.
  const rstime::Microseconds clockFrom =
      !sensorClock_ ? clockStarted_ : sensorClock_->firstTickUs() ? sensorClock_->firstTickUs() : sensorClock_->firstUs();
  const double clockSeconds = clockFrom > 0 ? static_cast<double>(clockStopped_ - clockFrom) / 1e6 : 0.0;
  const unsigned long long perceptionCycles = blackboard_.perception.read().cycles;
  std::printf("  clock: %s, %.2f s of it; perception %llu cycles, %.1f per second of it", clock_->name(),
              clockSeconds, perceptionCycles, clockSeconds > 0 ? perceptionCycles / clockSeconds : 0.0);
  if (sensorClock_)
    std::printf("; lockstep holds given up %llu", static_cast<unsigned long long>(sensorClock_->holdTimeouts()));
  std::printf("\n");
  const gc::GameInfo g = blackboard_.game.read();
  const teamcomm::TeamData t = blackboard_.team.read();
  std::printf("  game: %s (%s, %llu GameController packets accepted); team: %llu packets accepted\n",
              std::string(gc::name(g.state)).c_str(), std::string(gc::name(g.source)).c_str(),
              static_cast<unsigned long long>(g.accepted), static_cast<unsigned long long>(t.accepted));
  // What the receivers refused (issue 20: before, only DEBUG logging showed it), by reason.
  const auto dropped = [](const auto& counts, auto nameOf) {
    std::string out;
    unsigned long long total = 0;
    for (std::size_t i = 0; i < counts.size(); ++i) {
      if (counts[i] == 0) continue;
      total += counts[i];
      out += std::string(out.empty() ? "" : ", ") + std::string(nameOf(i)) + " " + std::to_string(counts[i]);
    }
    return std::to_string(total) + (out.empty() ? "" : " (" + out + ")");
  };
  std::printf("  rejected: GameController %s; team %s\n",
              dropped(g.dropped, [](std::size_t i) { return gc::name(static_cast<gc::Rejection>(i)); }).c_str(),
              dropped(t.dropped, [](std::size_t i) { return teamcomm::name(static_cast<teamcomm::Rejection>(i)); })
                  .c_str());
}

void Runswift::printSummary() const {
  printRecordingAndStreams();
  printClockAndGame();
}

// Until a shutdown signal or debug.shutdowntime (wall time, from `started`).
void waitForShutdown(const sigset_t& signals, double shutdownTime, rstime::Microseconds started) {
  const rstime::Microseconds deadline =
      shutdownTime > 0 ? started + static_cast<rstime::Microseconds>(shutdownTime * 1e6) : 0;
  while (true) {
    rstime::Microseconds waitUs = 1'000'000;
    if (deadline) {
      waitUs = deadline - rstime::nowUs();
      if (waitUs <= 0) return;
    }
    const timespec ts = rstime::toTimespec(waitUs);
    const int sig = sigtimedwait(&signals, nullptr, &ts);
    if (sig > 0) {
      llog(INFO) << "signal " << sig << ": shutting down";
      return;
    }
  }
}

}  // namespace

int main(int argc, char** argv) {
  if (printVersionIfAsked(argc, argv)) return 0;
  // Block the shutdown signals in every thread; main waits for them with sigtimedwait.
  sigset_t shutdownSignals;
  sigemptyset(&shutdownSignals);
  sigaddset(&shutdownSignals, SIGINT);
  sigaddset(&shutdownSignals, SIGTERM);
  sigaddset(&shutdownSignals, SIGHUP);
  pthread_sigmask(SIG_BLOCK, &shutdownSignals, nullptr);

  Configs configs;
  if (const std::optional<int> exitCode = loadConfigs(argc, argv, configs)) return *exitCode;
  startLogging(configs);

  const rstime::Microseconds started = rstime::nowUs();
  Runswift run(configs);  // outlives the watcher's threads
  {
    ThreadWatcher watcher;
    try {
      run.startCore(watcher);
    } catch (const std::runtime_error& e) {  // options::Error, PosFileError, RecordingError
      std::cerr << "runswift: " << e.what() << '\n';
      watcher.requestStop();
      watcher.join();
      run.stopRecording();
      rslog::shutdown();
      return 2;
    }
    run.startNetwork(watcher);
    SAY("runswift started");

    waitForShutdown(shutdownSignals, configs.core.shutdownTime, started);
    run.markClockStopped();
    watcher.requestStop();
    watcher.join();
    printThreadTable(watcher.stats(), (rstime::nowUs() - started) / 1e6);
    run.stopRecording();
    run.printSummary();
  }
  speech::shutdown();
  rslog::shutdown();
  return 0;
}
