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
    else
      t = std::make_unique<AgentTouch>(agent_);
    if (recorder_) t = std::make_unique<recording::RecordingTouch>(std::move(t), recorder_);  // raw, unfiltered
    if (clock_) t = std::make_unique<ClockedTouch>(std::move(t), clock_);
    return std::make_unique<FilteredTouch>(std::move(t));  // §6.16 sonar filter
  }
  std::unique_ptr<Effector> effector() const {
    if (config_.effector == "Null") return std::make_unique<NullEffector>();
    return std::make_unique<AgentEffector>(agent_);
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

void printSummary(const std::vector<ThreadStats>& stats, double seconds) {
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

}  // namespace

int main(int argc, char** argv) {
  // --version (issue 19): the commit, whether the tree was dirty and the shared block's layout,
  // which libagent's build info and nao_sync compare (libagent/core/BuildInfo.hpp).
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
      return 0;
    }
  }
  // Block the shutdown signals in every thread; main waits for them with sigtimedwait.
  sigset_t shutdownSignals;
  sigemptyset(&shutdownSignals);
  sigaddset(&shutdownSignals, SIGINT);
  sigaddset(&shutdownSignals, SIGTERM);
  sigaddset(&shutdownSignals, SIGHUP);
  pthread_sigmask(SIG_BLOCK, &shutdownSignals, nullptr);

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

  CoreConfig config;
  kinematics::KinematicsConfig kinematicsConfig;
  walk::WalkConfig walkConfig;
  vision::VisionConfig visionConfig;
  loc::LocalisationConfig localisationConfig;
  behaviour::BehaviourConfig behaviourConfig;
  gc::GameControllerConfig gameControllerConfig;
  teamcomm::TeamCommConfig teamCommConfig;
  recording::RecordingConfig recordingConfig;
  offnao::OffNaoConfig offNaoConfig;
  options::Loaded loaded;
  try {
    options::LoadSettings settings;
    settings.aliases = {{"touch", "motion.touch"}, {"effector", "motion.effector"},
                        {"camera", "vision.camera"}, {"log", "debug.log"},
                        {"logpath", "debug.logpath"}, {"shutdowntime", "debug.shutdowntime"}};
    loaded = options::load(argc, argv, desc, settings);
    if (loaded.helpRequested) {
      std::cout << desc << "\nShorthands on the command line:";
      for (const auto& [alias, key] : settings.aliases) std::cout << "  --" << alias << " = --" << key;
      std::cout << '\n';
      return 0;
    }
    config = coreConfig(loaded);
    kinematicsConfig = kinematics::kinematicsConfig(loaded.values);
    walkConfig = walk::walkConfig(loaded.values);
    visionConfig = vision::visionConfig(loaded.values);
    localisationConfig = loc::localisationConfig(loaded.values);
    behaviourConfig = behaviour::behaviourConfig(loaded.values);
    gameControllerConfig = gc::gameControllerConfig(loaded.values);
    teamCommConfig = teamcomm::teamCommConfig(loaded.values);
    recordingConfig = recording::recordingConfig(loaded.values);
    offNaoConfig = offnao::offNaoConfig(loaded.values);
    checkPerceptionStageNames(config.perceptionOff);
    if ((visionConfig.camera == "replay" || config.touch == "Replay") && recordingConfig.replayPath.empty())
      throw options::Error("vision.camera=replay and motion.touch=Replay play replay.path, which is not set");
  } catch (const std::invalid_argument& e) {  // a subsystem's validation names its key
    std::cerr << "runswift: " << e.what() << '\n';
    return 2;
  } catch (const options::Error& e) {
    std::cerr << "runswift: " << e.what() << '\n';
    return 2;
  }

  rslog::configure({config.logLevel, config.logPath == "-" ? std::string() : config.logPath, true, config.logMaxBytes});
  speech::configure(config.speech);
  llog(INFO) << "runswift starting as " << (loaded.robotName.empty() ? "?" : loaded.robotName)
             << ", player " << config.playerNumber << " of team " << config.teamNumber;
  for (const std::string& f : loaded.filesRead) llog(INFO) << "config file: " << f;
  if (!behaviourConfig.note.empty()) llog(INFO) << behaviourConfig.note;
  for (const std::string& note : loaded.notes) {  // worth seeing even with logging off
    llog(WARNING) << note;
    std::cerr << "runswift: " << note << '\n';
  }

  Blackboard blackboard;
  std::unique_ptr<Seams> seams;  // these outlive the watcher's threads
  std::shared_ptr<vision::Camera> camera;
  std::shared_ptr<const vision::ColourTable> colourTable;
  const rstime::Microseconds started = rstime::nowUs();
  // One clock, injected (utils/Clock.hpp): the modules' data times; Motion moves a dcm clock.
  std::shared_ptr<rstime::SensorClock> sensorClock;
  std::shared_ptr<const rstime::Clock> clock = std::make_shared<const rstime::MonotonicClock>();
  // A replay's Touch moves it to the recorded stamps: the recording's clock (issue 18).
  if (config.clockSource == "dcm" || config.touch == "Replay")
    clock = sensorClock = std::make_shared<rstime::SensorClock>();
  const rstime::Microseconds clockStarted = clock->nowUs();
  int exitCode = 0;
  // Recording (issue 18): always there, so an Off-Nao command can start it; record.path starts it now.
  auto recorder = std::make_shared<recording::Recorder>(recordingConfig, loaded.robotName);
  std::shared_ptr<recording::ReplaySource> replay;
  auto taps = std::make_shared<recording::TapList>();
  taps->add(recorder);
  auto offNaoFrames = std::make_shared<offnao::OffNaoFrameSlot>();
  auto offNaoStats = std::make_shared<offnao::OffNaoStats>();
  if (config.offnaoTransmitter) taps->add(offNaoFrames);
  // The Off-Nao remote control: the transmitter drives it, Perception applies it (steer()).
  auto remoteControl = config.offnaoTransmitter && config.perception ? std::make_shared<offnao::RemoteControl>() : nullptr;
  taps->add(remoteControl);
  {
    ThreadWatcher watcher;
    // Every thread starts here, so debug.crash reaches whichever it names.
    const auto startThread = [&](ThreadSpec spec) {
      if (const auto it = config.crash.find(spec.name); it != config.crash.end()) spec.inject = it->second;
      // The network threads live inside Boost.Asio: after a crash they go on on a fresh
      // thread (ThreadWatcher.hpp says why and what that guarantees).
      spec.freshThreadAfterCrash = spec.name == "gamecontroller" || spec.name == "naotransmitter" ||
                                   spec.name == "naoreceiver" || spec.name == "offnaotransmitter";
      // The blackboard sections those threads write, which the fresh thread takes over.
      if (spec.name == "gamecontroller") spec.handOver = [&] { blackboard.game.releaseWriter(); };
      if (spec.name == "naoreceiver") spec.handOver = [&] { blackboard.team.releaseWriter(); };
      watcher.start(std::move(spec));
    };
    try {
      if (visionConfig.camera == "replay" || config.touch == "Replay") {
        recording::ReplaySource::Settings rs;
        rs.path = recordingConfig.replayPath;
        rs.realTime = recordingConfig.replayRealTime;
        rs.sensors = config.touch == "Replay" && config.motion;
        rs.frames = visionConfig.camera == "replay" && config.perception;
        rs.onEnd = [] { ::kill(::getpid(), SIGTERM); };  // main's wait takes it: the normal shutdown
        replay = std::make_shared<recording::ReplaySource>(rs);
        llog(INFO) << "replaying " << rs.path << (rs.realTime ? " at its pace" : " as fast as it goes");
      }
      if (!recordingConfig.path.empty()) recorder->start();  // after the replay opened: no empty file if it did not
      if (config.motion) {
        // Connect and load once up front, so a missing libagent or a bad script fails at
        // start with a clear message, not inside a thread.
        seams = std::make_unique<Seams>(config, loaded, sensorClock, recorder, replay,
                                        [&watcher] { return watcher.stopRequested(); });
        makeStandardGenerators(config.posPath, walkConfig);
        if (!config.logMotion)
          llog(INFO) << "Motion thread logs errors only (debug.log.motion=false)";
        startThread({"motion",
                       [&] {
                         seams->reconnectIfReplaced();
                         return std::make_unique<MotionAdapter>(blackboard.behaviour, blackboard.motion,
                                                                blackboard.buttons, seams->touch(),
                                                                makeStandardGenerators(config.posPath, walkConfig),
                                                                seams->effector());
                       },
                       0, 20'000, config.motionPriority,
                       config.logMotion ? rslog::Level::DEBUG3 : rslog::Level::ERROR});
      }
      if (config.perception) {
        if (visionConfig.camera == "replay") {  // a recording's frames (recording/ReplaySource.hpp)
          colourTable = std::make_shared<const vision::ColourTable>(
              vision::ColourTable::load(visionConfig.colourTable));
          camera = std::make_shared<recording::ReplayCamera>(replay, [&watcher] { return watcher.stopRequested(); });
        }
        if (visionConfig.camera == "sim") {  // utils/simulator's rendered frames
          colourTable = std::make_shared<const vision::ColourTable>(
              vision::ColourTable::load(visionConfig.colourTable));
          camera = std::make_shared<vision::SimCamera>(visionConfig.simShmName, visionConfig.simTimeoutMs,
                                                       [&watcher] { return watcher.stopRequested(); });
        }
        if (visionConfig.camera == "perfect")  // the simulator's detections from ground truth (issue 15)
          camera = std::make_shared<vision::SimCamera>(visionConfig.simShmName, visionConfig.simTimeoutMs,
                                                       [&watcher] { return watcher.stopRequested(); }, true);
        if (visionConfig.camera == "nao") {
          colourTable = std::make_shared<const vision::ColourTable>(
              vision::ColourTable::load(visionConfig.colourTable));
          camera = std::make_shared<vision::NaoCamera>(visionConfig.topDevice,
                                                       visionConfig.bottomDevice,
                                                       visionConfig.settings);
        }
        // With a camera its frames clock the thread; without, a 30 Hz period of the injected clock does.
        ThreadSpec perception{"perception",
                       [&] {
                         PerceptionStageSettings s;
                         s.kinematics = kinematicsConfig;
                         s.colourTable = camera ? colourTable : nullptr;  // no camera: no pixel vision
                         s.localisation = localisationConfig;
                         s.behaviour = behaviour::StageSettings{behaviourConfig.enabled, behaviourConfig,
                                                                config.playerNumber, config.teamNumber};
                         s.defaultBody = config.defaultBody;
                         s.tap = taps;
                         s.off = config.perceptionOff;
                         return std::make_unique<PerceptionAdapter>(blackboard.motion, camera,
                                                                    makePerceptionStages(blackboard, *clock, s));
                       },
                       camera ? 0 : 33'333, camera ? 70'000 : 33'333, 0};
        perception.clock = clock;
        startThread(std::move(perception));
      }
    } catch (const std::runtime_error& e) {  // options::Error, PosFileError, RecordingError
      std::cerr << "runswift: " << e.what() << '\n';
      watcher.requestStop();
      watcher.join();
      recorder->stop();
      rslog::shutdown();
      return 2;
    }
    // The network threads (§3.4) block in their sockets for at most ~100 ms a tick. A port
    // that cannot be bound is an exception in the factory: logged, and retried with back-off.
    if (config.gameController)
      startThread({"gamecontroller",
                     [&] {
                       return std::make_unique<gc::GameControllerReceiver>(
                           gameControllerConfig, blackboard.game, &blackboard.buttons, &blackboard.own, *clock);
                     },
                     0, 250'000, 0});
    if (config.naoTransmitter)
      startThread({"naotransmitter",
                     [&] {
                       return std::make_unique<teamcomm::TeamTransmitter>(teamCommConfig, blackboard.own,
                                                                          &blackboard.game, *clock);
                     },
                     0, 250'000, 0});
    if (config.naoReceiver)
      startThread({"naoreceiver",
                     [&] { return std::make_unique<teamcomm::TeamReceiver>(teamCommConfig, blackboard.team, *clock); },
                     0, 250'000, 0});
    if (config.offnaoTransmitter)  // §3.4.3: the desktop tool's stream and commands (issue 18)
      startThread({"offnaotransmitter",
                   [&] {
                     return std::make_unique<offnao::OffNaoTransmitter>(offNaoConfig, blackboard, offNaoFrames,
                                                                        recorder, offNaoStats, loaded.robotName,
                                                                        remoteControl, camera);
                   },
                   0, 250'000, 0});
    SAY("runswift started");

    // Wait for a shutdown signal or the configured run time.
    const rstime::Microseconds deadline =
        config.shutdownTime > 0 ? started + static_cast<rstime::Microseconds>(config.shutdownTime * 1e6) : 0;
    while (true) {
      rstime::Microseconds waitUs = 1'000'000;
      if (deadline) {
        waitUs = deadline - rstime::nowUs();
        if (waitUs <= 0) break;
      }
      const timespec ts = rstime::toTimespec(waitUs);
      const int sig = sigtimedwait(&shutdownSignals, nullptr, &ts);
      if (sig > 0) {
        llog(INFO) << "signal " << sig << ": shutting down";
        break;
      }
    }
    const rstime::Microseconds clockStopped = clock->nowUs();  // a simulator cycles on while we stop
    watcher.requestStop();
    watcher.join();
    printSummary(watcher.stats(), (rstime::nowUs() - started) / 1e6);
    recorder->stop();
    if (const recording::RecorderStats r = recorder->stats(); !r.path.empty())
      std::printf("  recording: %s, %llu records (%llu camera frames), %llu bytes in %llu files (%llu old ones "
                  "deleted); %llu dropped (queue full), %llu over the size cap%s%s\n",
                  r.path.c_str(), static_cast<unsigned long long>(r.records), static_cast<unsigned long long>(r.frames),
                  static_cast<unsigned long long>(r.bytes), static_cast<unsigned long long>(r.files),
                  static_cast<unsigned long long>(r.deleted), static_cast<unsigned long long>(r.dropped),
                  static_cast<unsigned long long>(r.capped), r.error.empty() ? "" : "; stopped: ", r.error.c_str());
    if (config.offnaoTransmitter) {
      const offnao::OffNaoStats& o = *offNaoStats;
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
                  static_cast<unsigned long long>(offNaoFrames->busy()), static_cast<unsigned long long>(o.commands.load()),
                  static_cast<unsigned long long>(o.refusedTotal()), refused.c_str());
      if (remoteControl && remoteControl->received() > 0)
        std::printf("  remote control: %llu commands, %llu cycles driven, %llu stood (a command lapsed), %llu ended "
                    "by the game\n",
                    static_cast<unsigned long long>(remoteControl->received()),
                    static_cast<unsigned long long>(remoteControl->steered()),
                    static_cast<unsigned long long>(remoteControl->lapsed()),
                    static_cast<unsigned long long>(remoteControl->endedByGame()));
    }
    if (replay) {
      const recording::ReplaySource::Stats r = replay->stats();
      std::printf("  replay: %s, %llu sensor frames and %llu camera frames played%s%s\n", replay->path().c_str(),
                  static_cast<unsigned long long>(r.sensors), static_cast<unsigned long long>(r.frames),
                  r.ended ? "; " : "", r.endReason.c_str());
    }
    const MotionBlackboard m = blackboard.motion.read();
    const BehaviourBlackboard b = blackboard.behaviour.read();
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
        !sensorClock ? clockStarted : sensorClock->firstTickUs() ? sensorClock->firstTickUs() : sensorClock->firstUs();
    const double clockSeconds = clockFrom > 0 ? static_cast<double>(clockStopped - clockFrom) / 1e6 : 0.0;
    const unsigned long long perceptionCycles = blackboard.perception.read().cycles;
    std::printf("  clock: %s, %.2f s of it; perception %llu cycles, %.1f per second of it", clock->name(),
                clockSeconds, perceptionCycles, clockSeconds > 0 ? perceptionCycles / clockSeconds : 0.0);
    if (sensorClock)
      std::printf("; lockstep holds given up %llu", static_cast<unsigned long long>(sensorClock->holdTimeouts()));
    std::printf("\n");
    const gc::GameInfo g = blackboard.game.read();
    const teamcomm::TeamData t = blackboard.team.read();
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
  speech::shutdown();
  rslog::shutdown();
  return exitCode;
}
