// runswift (report §3.1.2): reads the options, starts the threads they enable under the
// thread watcher, and runs until SIGINT/SIGTERM (or debug.shutdowntime), then stops every
// thread cleanly and prints what each one did.
#include <signal.h>
#include <unistd.h>

#include <cstdio>
#include <iostream>
#include <memory>

#include "CoreOptions.hpp"
#include "blackboard/Blackboard.hpp"
#include "motion/MotionAdapter.hpp"
#include "motion/effector/AgentEffector.hpp"
#include "motion/effector/NullEffector.hpp"
#include "motion/generator/DistributedGenerator.hpp"
#include "motion/generator/PosFile.hpp"
#include "motion/touch/AgentTouch.hpp"
#include "motion/touch/FilteredTouch.hpp"
#include "motion/touch/NullTouch.hpp"
#include "perception/PerceptionAdapter.hpp"
#include "thread/ThreadWatcher.hpp"
#include "utils/llog.hpp"
#include "utils/speech.hpp"
#include "utils/time.hpp"

namespace {

// The Motion seams. The libagent connection is made once per process and shared by Touch and
// Effector; a Motion module rebuilt after a crash reuses it (it holds the runswift lock).
class Seams {
 public:
  Seams(const CoreConfig& c, const options::Loaded& l) : config_(c) {
    if (c.touch == "Agent" || c.effector == "Agent")
      agent_ = std::make_shared<agentblock::AgentClient>(agentConnectionConfig(l.values));
  }
  std::unique_ptr<Touch> touch() const {
    std::unique_ptr<Touch> t;
    if (config_.touch == "Null")
      t = std::make_unique<NullTouch>();
    else
      t = std::make_unique<AgentTouch>(agent_);
    return std::make_unique<FilteredTouch>(std::move(t));  // §6.16 sonar filter
  }
  std::unique_ptr<Effector> effector() const {
    if (config_.effector == "Null") return std::make_unique<NullEffector>();
    return std::make_unique<AgentEffector>(agent_);
  }

 private:
  const CoreConfig& config_;
  std::shared_ptr<agentblock::AgentClient> agent_;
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

  CoreConfig config;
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
  } catch (const options::Error& e) {
    std::cerr << "runswift: " << e.what() << '\n';
    return 2;
  }

  rslog::configure({config.logLevel, config.logPath == "-" ? std::string() : config.logPath, true});
  speech::configure(config.speech);
  llog(INFO) << "runswift starting as " << (loaded.robotName.empty() ? "?" : loaded.robotName)
             << ", player " << config.playerNumber << " of team " << config.teamNumber;
  for (const std::string& f : loaded.filesRead) llog(INFO) << "config file: " << f;

  Blackboard blackboard;
  std::unique_ptr<Seams> seams;  // outlives the watcher's threads
  const rstime::Microseconds started = rstime::nowUs();
  int exitCode = 0;
  {
    ThreadWatcher watcher;
    try {
      if (config.motion) {
        // Connect and load once up front, so a missing libagent or a bad script fails at
        // start with a clear message, not inside a thread.
        seams = std::make_unique<Seams>(config, loaded);
        makeStandardGenerators(config.posPath);
        if (!config.logMotion)
          llog(INFO) << "Motion thread logs errors only (debug.log.motion=false)";
        watcher.start({"motion",
                       [&] {
                         return std::make_unique<MotionAdapter>(blackboard, seams->touch(),
                                                                makeStandardGenerators(config.posPath),
                                                                seams->effector());
                       },
                       0, 20'000, config.motionPriority,
                       config.logMotion ? rslog::Level::DEBUG3 : rslog::Level::ERROR});
      }
      if (config.perception) {
        if (config.camera != "None")
          llog(WARNING) << "vision.camera=" << config.camera
                        << ": no camera seam in this build yet; Perception runs at 30 Hz without frames";
        watcher.start({"perception",
                       [&] { return std::make_unique<PerceptionAdapter>(blackboard, config.defaultBody); },
                       33'333, 33'333, 0});
      }
    } catch (const std::runtime_error& e) {  // options::Error, PosFileError
      std::cerr << "runswift: " << e.what() << '\n';
      watcher.requestStop();
      watcher.join();
      rslog::shutdown();
      return 2;
    }
    for (const char* t : {"gamecontroller", "naotransmitter", "naoreceiver", "offnaotransmitter"})
      llog(INFO) << t << ": not part of this build yet";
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
    watcher.requestStop();
    watcher.join();
    printSummary(watcher.stats(), (rstime::nowUs() - started) / 1e6);
    const MotionBlackboard m = blackboard.motion.read();
    const BehaviourBlackboard b = blackboard.behaviour.read();
    std::printf("  blackboard: motion published %llu sensor frames (%llu DCM cycles missed), "
                "perception published %llu action commands\n",
                static_cast<unsigned long long>(m.ticks),
                static_cast<unsigned long long>(m.missedFrames),
                static_cast<unsigned long long>(b.cycles));
  }
  speech::shutdown();
  rslog::shutdown();
  return exitCode;
}
