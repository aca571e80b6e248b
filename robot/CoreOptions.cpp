#include "CoreOptions.hpp"

#include <algorithm>

#include <boost/program_options/value_semantic.hpp>
#include <filesystem>

namespace po = options::po;

void addCoreOptions(po::options_description& all) {
  const CoreConfig d;
  po::options_description player("Player");
  player.add_options()
      ("player.number", po::value<int>()->default_value(d.playerNumber), "player number, 1..11")
      ("player.team", po::value<int>()->default_value(d.teamNumber), "SPL team number");

  po::options_description network("Network");
  network.add_options()
      ("network.field", po::value<bool>()->default_value(false),
       "on the field network: team packets and GameController return packets may go beyond "
       "loopback, and off-host GameControllers are heard (only the robot's field.cfg sets it)");

  po::options_description debug("Debugging and threads");
  debug.add_options()
      ("debug.log", po::value<std::string>()->default_value("SILENT"),
       "log level: SILENT QUIET ERROR WARNING INFO VERBOSE DEBUG1 DEBUG2 DEBUG3")
      ("debug.log.motion", po::value<bool>()->default_value(d.logMotion),
       "let the real-time Motion thread log below ERROR")
      ("debug.logpath", po::value<std::string>()->default_value(d.logPath),
       "directory for the per-module log files ('-' for stderr)")
      ("debug.shutdowntime", po::value<double>()->default_value(d.shutdownTime),
       "stop after this many seconds (0: run until SIGINT/SIGTERM)")
      ("debug.log.maxkb", po::value<long>()->default_value(static_cast<long>(d.logMaxBytes / 1024)),
       "cap on each module's log file (KiB); a full one becomes <module>.log.1 (0: no cap)")
      ("debug.crash", po::value<std::string>()->default_value(""),
       "tests only: MODULE:signal|exception[:N] breaks that thread's module at tick N (default 10), "
       "once, to test its recovery; comma-separated for several")
      ("debug.perception", po::value<bool>()->default_value(true), "run the Perception thread")
      ("debug.perception.off", po::value<std::string>()->default_value(""),
       "Perception stages to leave out, comma-separated (kinematics, vision, perception, teamandgame, "
       "localisation, teamreport, behaviour, taps; perception/PerceptionStages.hpp)")
      ("debug.motion", po::value<bool>()->default_value(true), "run the Motion thread")
      ("debug.gamecontroller", po::value<bool>()->default_value(true),
       "run the GameController receiver thread")
      ("debug.naotransmitter", po::value<bool>()->default_value(true),
       "run the team-communication transmitter thread")
      ("debug.naoreceiver", po::value<bool>()->default_value(true),
       "run the team-communication receiver thread")
      ("debug.offnaotransmitter", po::value<bool>()->default_value(true),
       "run the Off-Nao transmitter thread");

  po::options_description motion("Motion");
  motion.add_options()
      ("motion.touch", po::value<std::string>()->default_value(d.touch),
       "where sensors come from: Agent (libagent's shared memory), Null (offline, 100 Hz) or Replay "
       "(replay.path's sensor frames, on their clock)")
      ("motion.effector", po::value<std::string>()->default_value(d.effector),
       "where joint commands go: Agent or Null (dropped)")
      ("motion.priority", po::value<int>()->default_value(d.motionPriority),
       "SCHED_FIFO priority of the Motion thread (0: normal scheduling)")
      ("motion.clock", po::value<std::string>()->default_value(d.clockSource),
       "the clock every module runs on (utils/Clock.hpp): monotonic (the robot) or dcm (the newest "
       "sensor frame's DCM stamp, which the Motion thread passes on: the simulator's time)")
      ("motion.path", po::value<std::string>()->default_value(d.posPath),
       "directory of the .pos keyframe scripts (getupFront.pos, getupBack.pos, goalieSit.pos); "
       "empty: <config directory>/pos (the robot's /home/nao/data/pos, a checkout's config/pos)")
      ("default.body", po::value<std::string>()->default_value("NONE"),
       "body action while no behaviour runs (e.g. NONE, STAND, DEAD, REF_PICKUP)")
      ("default.forward", po::value<int>()->default_value(0), "default walk forward, mm/step")
      ("default.left", po::value<int>()->default_value(0), "default walk left, mm/step")
      ("default.turn", po::value<float>()->default_value(0.0f), "default walk turn, rad/step")
      ("default.power", po::value<float>()->default_value(1.0f), "default kick power, 0..1");

  po::options_description speech("Speech");
  speech.add_options()
      ("speech.output", po::value<std::string>()->default_value("speaker"),
       "where SAY() goes: speaker (flite to the sound card), wav, log or none")
      ("speech.wavdir", po::value<std::string>()->default_value("speech"),
       "directory for speech.output=wav, one WAV per utterance");

  all.add(player).add(network).add(debug).add(motion).add(speech);
}

namespace {
template <typename Pred>
void require(const options::Loaded& l, const std::string& key, Pred ok, const std::string& what) {
  if (!ok()) throw options::Error(l.describe(key) + ": " + what);
}

std::string oneOf(const options::Loaded& l, const std::string& key,
                  std::initializer_list<const char*> allowed) {
  const std::string v = l.get<std::string>(key);
  std::string list;
  for (const char* a : allowed) {
    if (v == a) return v;
    list += std::string(list.empty() ? "" : ", ") + a;
  }
  throw options::Error(l.describe(key) + ": '" + v + "' is not one of " + list);
}
}  // namespace

CoreConfig coreConfig(const options::Loaded& l) {
  CoreConfig c;
  c.playerNumber = l.get<int>("player.number");
  require(l, "player.number", [&] { return c.playerNumber >= 1 && c.playerNumber <= 11; },
          "must be 1..11");
  c.teamNumber = l.get<int>("player.team");
  require(l, "player.team", [&] { return c.teamNumber >= 0 && c.teamNumber <= 255; },
          "must be 0..255");

  const auto level = rslog::levelFromName(l.get<std::string>("debug.log"));
  require(l, "debug.log", [&] { return level.has_value(); },
          "'" + l.get<std::string>("debug.log") + "' is not a log level");
  c.logLevel = *level;
  c.logMotion = l.get<bool>("debug.log.motion");
  c.logPath = l.get<std::string>("debug.logpath");
  c.shutdownTime = l.get<double>("debug.shutdowntime");
  require(l, "debug.shutdowntime", [&] { return c.shutdownTime >= 0 && c.shutdownTime <= 1e9; },
          "must be 0..1e9 s");
  const long maxKb = l.get<long>("debug.log.maxkb");
  require(l, "debug.log.maxkb", [&] { return maxKb >= 0 && maxKb <= (1L << 30); }, "must be 0..2^30 KiB");
  c.logMaxBytes = static_cast<std::uintmax_t>(maxKb) * 1024;
  try {
    c.crash = parseFaultInjections(l.get<std::string>("debug.crash"),
                                   {"motion", "perception", "gamecontroller", "naotransmitter", "naoreceiver"});
  } catch (const std::invalid_argument& e) {
    throw options::Error(l.describe("debug.crash") + ": " + e.what());
  }
  c.perception = l.get<bool>("debug.perception");
  {
    const std::string off = l.get<std::string>("debug.perception.off");
    std::size_t from = 0;
    while (from <= off.size() && !off.empty()) {
      const std::size_t comma = std::min(off.find(',', from), off.size());
      std::string name = off.substr(from, comma - from);
      name.erase(0, name.find_first_not_of(" \t"));
      name.erase(name.find_last_not_of(" \t") + 1);
      require(l, "debug.perception.off", [&] { return !name.empty(); }, "an empty stage name in '" + off + "'");
      c.perceptionOff.push_back(name);
      from = comma + 1;
    }
  }
  c.motion = l.get<bool>("debug.motion");
  c.gameController = l.get<bool>("debug.gamecontroller");
  c.naoTransmitter = l.get<bool>("debug.naotransmitter");
  c.naoReceiver = l.get<bool>("debug.naoreceiver");
  c.offnaoTransmitter = l.get<bool>("debug.offnaotransmitter");

  c.touch = oneOf(l, "motion.touch", {"Agent", "Null", "Replay"});
  c.effector = oneOf(l, "motion.effector", {"Agent", "Null"});
  c.clockSource = oneOf(l, "motion.clock", {"monotonic", "dcm"});
  require(l, "motion.clock", [&] { return c.clockSource != "dcm" || c.motion; },
          "dcm needs the Motion thread (debug.motion=true): it is what moves that clock");
  c.motionPriority = l.get<int>("motion.priority");
  c.posPath = l.get<std::string>("motion.path");
  // The scripts live beside the config files on the robot (/home/nao/data/pos) and in a checkout
  // (config/pos), so one default serves both.
  if (c.posPath.empty()) c.posPath = (std::filesystem::path(l.configDir) / "pos").string();
  require(l, "motion.priority", [&] { return c.motionPriority >= 0 && c.motionPriority <= 99; },
          "must be 0..99");

  const auto body = ActionCommand::actionTypeFromName(l.get<std::string>("default.body"));
  require(l, "default.body", [&] { return body.has_value(); },
          "'" + l.get<std::string>("default.body") + "' is not a body action");
  c.defaultBody.actionType = *body;
  c.defaultBody.forward = l.get<int>("default.forward");
  c.defaultBody.left = l.get<int>("default.left");
  c.defaultBody.turn = l.get<float>("default.turn");
  c.defaultBody.power = l.get<float>("default.power");
  require(l, "default.power", [&] { return c.defaultBody.power >= 0 && c.defaultBody.power <= 1; },
          "must be 0..1");

  const std::string out = oneOf(l, "speech.output", {"speaker", "wav", "log", "none"});
  c.speech.output = out == "speaker" ? speech::Output::Speaker
                    : out == "wav"   ? speech::Output::Wav
                    : out == "log"   ? speech::Output::Log
                                     : speech::Output::None;
  c.speech.wavDirectory = l.get<std::string>("speech.wavdir");
  return c;
}
