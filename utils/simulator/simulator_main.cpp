// simulator: Naos on a 2010 SPL field with the real binaries in the loop (issue 4). Loads
// libagent.so as NaoQi would, one Agent per robot; starts the runswift processes the scenario
// needs (or waits for ones started by hand: --attach, e.g. one under gdb); runs the scenario
// on the lockstep or the real-time clock; stops every runswift; prints what happened.
//
//   simulator --scenario config/simulator/scenarios/stand.scn [--truth truth.csv] [--attach]
#include <signal.h>

#include <algorithm>
#include <boost/program_options.hpp>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>

#include "Match.hpp"
#include "Simulation.hpp"
#include "WorldSetup.hpp"
#include "core/AgentConfig.hpp"
#include "utils/options.hpp"

namespace po = boost::program_options;

namespace {
volatile int g_interrupted = 0;
void onSignal(int) { g_interrupted = 1; }

void printSummary(const sim::Simulation& s, const sim::SimulationSummary& r) {
  std::printf("simulator: %s, %d robot(s), %s clock%s\n", s.scenario().path.c_str(), s.robotCount(),
              sim::name(s.scenario().clock),
              s.scenario().cameras ? (std::string(", cameras ") + sim::name(s.scenario().cameraMode)).c_str() : "");
  std::printf("  %.2f s simulated in %.2f s wall (%.2fx real time); start-up %.2f s wall (%llu cycles)\n",
              r.simulatedSeconds, r.wallSeconds, r.wallSeconds > 0 ? r.simulatedSeconds / r.wallSeconds : 0.0,
              r.startupWallSeconds, static_cast<unsigned long long>(r.startupCycles));
  for (int i = 0; i < s.robotCount(); ++i) {
    const sim::RobotSummary& rs = r.robots[static_cast<std::size_t>(i)];
    const auto& c = rs.status.counters;
    std::printf("  robot%d: %s (torso %.0f mm, lowest %.0f mm)%s; libagent %s, %llu commands forwarded, %llu missed "
                "cycles, %llu safety sit(s); runswift %s",
                i, rs.fallen ? "FALLEN" : "standing", rs.finalTorsoHeight * 1000, rs.minTorsoHeight * 1000,
                rs.everFallen && !rs.fallen ? " (fell on the way)" : "", std::string(libagent::name(rs.status.mode)).c_str(),
                static_cast<unsigned long long>(c.commandsForwarded), static_cast<unsigned long long>(c.missedCycles),
                static_cast<unsigned long long>(c.safetySits), rs.runswift.c_str());
    if (rs.cameraFrames) std::printf("; %llu camera frames", static_cast<unsigned long long>(rs.cameraFrames));
    const double moved = std::hypot(rs.end.x - rs.start.x, rs.end.y - rs.start.y), t = r.simulatedSeconds;
    const double turnedDeg = rs.turned * 180 / M_PI;
    std::printf("\n           moved from (%.0f, %.0f, %.0f deg) to (%.0f, %.0f, %.0f deg) mm: %.0f mm, %.1f cm/s; "
                "turned %.0f deg, %.1f deg/s (whole run, stand-up included)\n",
                rs.start.x, rs.start.y, rs.start.heading * 180 / M_PI, rs.end.x, rs.end.y, rs.end.heading * 180 / M_PI,
                moved, t > 0 ? moved / t / 10 : 0.0, turnedDeg, t > 0 ? turnedDeg / t : 0.0);
    if (rs.secondHalfSeconds > 0)
      std::printf("           second half (%.1f s): %.1f cm/s, %.1f deg/s\n", rs.secondHalfSeconds,
                  rs.secondHalfMoved / rs.secondHalfSeconds / 10, rs.secondHalfTurned * 180 / M_PI / rs.secondHalfSeconds);
  }
  // Where the ball went: a kick scenario's result (§6.9, §6.10).
  std::printf("  ball: from (%.0f, %.0f) to (%.0f, %.0f) mm: moved %.0f mm\n", r.ballStart.x, r.ballStart.y, r.ballEnd.x,
              r.ballEnd.y, std::hypot(r.ballEnd.x - r.ballStart.x, r.ballEnd.y - r.ballStart.y));
}
}  // namespace

int main(int argc, char** argv) {
  po::options_description desc("simulator options");
  desc.add_options()("help,h", "print the options and exit")(
      "scenario", po::value<std::string>(), "scenario file (config/simulator/scenarios/*.scn)")(
      "config", po::value<std::string>()->default_value(sim::defaultConfigPath()),
      "simulator settings file (INI), applied under the command line")(
      "agent", po::value<std::string>()->default_value(SIM_DEFAULT_AGENT), "libagent.so to load")(
      "runswift", po::value<std::string>()->default_value(SIM_DEFAULT_RUNSWIFT), "runswift binary to start")(
      "source-dir", po::value<std::string>()->default_value(SIM_SOURCE_DIR), "tree holding config/ (for runswift)")(
      "run-dir", po::value<std::string>(), "runswift logs go here (default /tmp/runswift-sim.<pid>)")(
      "truth", po::value<std::string>(), "write the ground truth (CSV, GroundTruth.hpp) to this file")(
      "camera-truth", po::value<std::string>(),
      "write each rendered frame's true camera pose (CSV: DCM stamp, robot, camera 0 top / 1 bottom, "
      "field x/y/z mm, pitch below horizontal, roll, yaw rad) to this file")(
      "results", po::value<std::string>(), "a [match] scenario: write the match's results (JSON) to this file")(
      "half", po::value<double>(), "a [match] scenario: seconds of PLAYING a half")(
      "players", po::value<int>(), "a [match] scenario: players a team, 1..5")(
      "gc-version", po::value<int>(), "a [match] scenario: the GameController's protocol, 7 or 18")(
      "seed", po::value<int>(), "the scenario's seed (sensor and camera noise)")(
      "clock", po::value<std::string>(), "lockstep | realtime (overrides the scenario)")(
      "duration", po::value<double>(), "simulated seconds (overrides the scenario)")(
      "cameras", po::value<std::string>(),
      "off | on (the camera each runswift selected) | both | perfect (no rendering: detections from ground truth); "
      "overrides the scenario")(
      "perfect", po::bool_switch(), "perfect perception: the same as --cameras perfect")(
      "attach", po::bool_switch(), "do not start runswift: wait for ones started by hand (the command is printed)")(
      "button-start", po::bool_switch(),
      "do not start runswift: libagent starts it on three chest clicks through the image's start-runswift, "
      "as on the robot (the scenario's runswift = start robots become runswift = button)")(
      "tag", po::value<std::string>(), "IPC names /rs-sim-<tag>-r<i>-... (default: the process id)")(
      "lockstep-timeout-ms", po::value<int>()->default_value(2000), "lockstep: longest wait for a runswift's command")(
      "startup-timeout", po::value<double>()->default_value(60), "s of wall time for every runswift to take control")(
      "runswift-arg", po::value<std::vector<std::string>>()->composing(),
      "one more argument for every started runswift (repeat)")(
      "verbose,v", "print libagent's log lines");
  libagent::addAgentOptions(desc);
  sim::addSimulatorOptions(desc);
  po::variables_map vm;
  if (const auto exit = options::parseToolCommandLine("simulator", argc, argv, desc, vm)) return *exit;
  if (!vm.count("scenario")) {
    std::cerr << "simulator: --scenario FILE is required (see config/simulator/scenarios/)\n";
    return 2;
  }
  try {
    const sim::SimConfig config =
        sim::simulatorConfig(vm, sim::loadSimulatorConfig(vm["config"].as<std::string>()));
    sim::Scenario scenario = sim::loadScenario(vm["scenario"].as<std::string>());
    if (vm.count("clock")) {
      const std::string c = vm["clock"].as<std::string>();
      if (c == "lockstep") scenario.clock = sim::ClockMode::Lockstep;
      else if (c == "realtime") scenario.clock = sim::ClockMode::RealTime;
      else throw std::invalid_argument("--clock must be lockstep or realtime, not '" + c + "'");
    }
    if (vm.count("duration")) {
      scenario.duration = vm["duration"].as<double>();
      if (!(scenario.duration > 0 && scenario.duration <= sim::kMaxDurationS))
        throw std::invalid_argument("--duration must be positive and at most " +
                                    std::to_string(static_cast<long>(sim::kMaxDurationS)) + " s");
    }
    if (vm.count("cameras")) {
      const std::string c = vm["cameras"].as<std::string>();
      if (!sim::setCameras(scenario, c))
        throw std::invalid_argument("--cameras must be off, on, both or perfect, not '" + c + "'");
    }
    if (vm["perfect"].as<bool>()) {
      if (vm.count("cameras") && vm["cameras"].as<std::string>() != "perfect")
        throw std::invalid_argument("--perfect and --cameras " + vm["cameras"].as<std::string>() + " contradict each other");
      sim::setCameras(scenario, "perfect");
    }
    if (vm.count("seed")) {
      const int seed = vm["seed"].as<int>();
      if (seed < 0) throw std::invalid_argument("--seed must be >= 0");
      scenario.seed = static_cast<unsigned>(seed);
    }
    for (const char* k : {"half", "players", "gc-version"})
      if (vm.count(k) && !scenario.match)
        throw std::invalid_argument(std::string("--") + k + " needs a scenario with a [match] section");
    if (scenario.match) {
      sim::MatchRules& rules = scenario.match->rules;
      if (vm.count("half")) {
        rules.halfS = vm["half"].as<double>();
        if (!(rules.halfS > 0 && rules.halfS <= 3600)) throw std::invalid_argument("--half must be in (0, 3600] s");
        // Long enough for both halves and their READY/SET, whatever the scenario's duration.
        scenario.duration = std::max(scenario.duration, 2 * (rules.halfS + rules.initialS + rules.readyS + rules.setS) +
                                                            rules.halftimeS + 10);
      }
      if (vm.count("players")) {
        rules.playersPerTeam = vm["players"].as<int>();
        if (rules.playersPerTeam < 1 || rules.playersPerTeam > 5) throw std::invalid_argument("--players must be 1..5");
      }
      if (vm.count("gc-version")) {
        rules.gcVersion = vm["gc-version"].as<int>();
        if (rules.gcVersion != 7 && rules.gcVersion != 18) throw std::invalid_argument("--gc-version must be 7 or 18");
      }
    }
    if (vm["attach"].as<bool>())
      for (auto& r : scenario.robots)
        if (r.runswift == sim::RunswiftMode::Start) r.runswift = sim::RunswiftMode::Attach;
    if (vm["button-start"].as<bool>()) {
      if (vm["attach"].as<bool>()) throw std::invalid_argument("--attach and --button-start contradict each other");
      for (auto& r : scenario.robots)
        if (r.runswift == sim::RunswiftMode::Start) r.runswift = sim::RunswiftMode::Button;
    }

    sim::SimulationOptions o;
    o.agentLibrary = vm["agent"].as<std::string>();
    o.runswift = vm["runswift"].as<std::string>();
    o.sourceDir = vm["source-dir"].as<std::string>();
    o.runDir = vm.count("run-dir") ? vm["run-dir"].as<std::string>() : "/tmp/runswift-sim." + std::to_string(::getpid());
    if (vm.count("tag")) o.tag = vm["tag"].as<std::string>();
    if (vm.count("truth")) o.truthPath = vm["truth"].as<std::string>();
    if (vm.count("camera-truth")) o.cameraTruthPath = vm["camera-truth"].as<std::string>();
    if (vm.count("runswift-arg")) o.runswiftArgs = vm["runswift-arg"].as<std::vector<std::string>>();
    o.agent = libagent::agentConfig(vm);
    const int timeoutMs = vm["lockstep-timeout-ms"].as<int>();
    if (timeoutMs <= 0) throw std::invalid_argument("--lockstep-timeout-ms must be positive");
    o.lockstepTimeoutUs = rstime::Microseconds{timeoutMs} * 1000;
    o.startupTimeoutS = vm["startup-timeout"].as<double>();
    o.echoAgentLog = vm.count("verbose") > 0;
    o.interrupted = &g_interrupted;

    ::signal(SIGINT, onSignal);
    ::signal(SIGTERM, onSignal);
    ::signal(SIGPIPE, SIG_IGN);
    if (vm.count("results") && !scenario.match)
      throw std::invalid_argument("--results needs a scenario with a [match] section");
    sim::Simulation simulation(config, scenario, o);
    std::printf("simulator: %s: %d robot(s), %.1f s, %s clock; runswift logs in %s\n", scenario.path.c_str(),
                simulation.robotCount(), scenario.duration, sim::name(scenario.clock), o.runDir.c_str());
    std::fflush(stdout);
    const sim::SimulationSummary r = simulation.run();
    printSummary(simulation, r);
    if (!o.truthPath.empty()) std::printf("  ground truth: %s\n", o.truthPath.c_str());
    if (const sim::Match* m = simulation.match()) {
      std::printf("%s", m->summaryText().c_str());
      if (vm.count("results")) {
        const std::string path = vm["results"].as<std::string>();
        // Written whole to a temporary file, then renamed: a reader never sees half a file.
        const std::string tmp = path + ".tmp";
        {
          std::ofstream out(tmp);
          out << m->resultsJson(r.simulatedSeconds, r.wallSeconds);
          if (!out) throw std::runtime_error(tmp + ": cannot write the match results");
        }
        std::filesystem::rename(tmp, path);
        std::printf("  match results: %s\n", path.c_str());
        std::string prefix = path;
        if (prefix.size() > 5 && prefix.substr(prefix.size() - 5) == ".json") prefix.resize(prefix.size() - 5);
        for (const std::string& png : m->writePathPngs(prefix)) std::printf("  paths: %s\n", png.c_str());
      }
    }
  } catch (const std::exception& e) {
    std::cerr << "simulator: " << e.what() << '\n';
    return 1;
  }
  return g_interrupted ? 130 : 0;
}
