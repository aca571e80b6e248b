// The options of runswift's core (§3.5 and the digest's configuration keys): who the robot
// is, what to log, which threads to run and which seams (Touch/Effector/Camera) to use.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "thread/FaultInjection.hpp"
#include "utils/llog.hpp"
#include "utils/options.hpp"
#include "utils/speech.hpp"
#include "types/ActionCommand.hpp"

struct CoreConfig {
  int playerNumber = 2;  // 2010 default
  int teamNumber = 19;   // rUNSWift's SPL team number

  rslog::Level logLevel = rslog::Level::SILENT;
  bool logMotion = false;  // the Motion thread is real-time: off unless asked (§6.3)
  std::string logPath = "/var/volatile/runswift";  // a RAM disk on the Nao (§3.2.1)
  double shutdownTime = 0;  // s; 0: run until SIGINT/SIGTERM
  std::uintmax_t logMaxBytes = 1u << 20;  // per module log file, then rotated (llog.hpp)
  std::map<std::string, FaultInjection> crash;  // debug.crash, by thread name

  bool perception = true, motion = true, gameController = true, naoTransmitter = true,
       naoReceiver = true, offnaoTransmitter = true;
  std::vector<std::string> perceptionOff;  // Perception stages left out (perception/PerceptionStages.hpp)

  std::string touch = "Agent";     // Agent | Null | Replay (recording/ReplaySource.hpp)
  std::string effector = "Agent";  // Agent | Null
  std::string clockSource = "monotonic";  // monotonic | dcm (utils/Clock.hpp)
  int motionPriority = 0;          // SCHED_FIFO priority of the Motion thread; 0: normal
  std::string posPath;  // .pos keyframe scripts (§6.11); empty: <config directory>/pos

  ActionCommand::Body defaultBody{};  // what Motion does while behaviour is not running

  speech::Config speech{};
};

void addCoreOptions(options::po::options_description& desc);
// Throws options::Error naming the key and where its value came from.
CoreConfig coreConfig(const options::Loaded& loaded);
