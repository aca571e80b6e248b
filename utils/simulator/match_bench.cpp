// match_bench: how fast a simulated match runs on this machine (issue 15's targets: a 3 v 3
// match in lockstep at >= 0.5x real time with one rendered camera per robot, >= 5x with perfect
// perception), in simulated seconds per wall second over the whole match (start-up excluded):
// config/simulator/scenarios/match.scn, six real runswifts and libagent.so, the referee and the
// GameController in the loop. Prints figures; asserts nothing.
//
//   match_bench [--half 15] [--players 3] [--modes on,perfect,off]
#include <sys/resource.h>

#include <boost/program_options.hpp>
#include <cstdio>
#include <iostream>
#include <sstream>

#include "BenchSupport.hpp"
#include "Match.hpp"
#include "Simulation.hpp"
#include "WorldSetup.hpp"
#include "utils/options.hpp"

namespace po = boost::program_options;
using sim::bench::cpuSeconds;

int main(int argc, char** argv) {
  po::options_description desc("match_bench options");
  desc.add_options()("help,h", "print the options and exit")(
      "config", po::value<std::string>()->default_value(sim::defaultConfigPath()), "simulator settings file")(
      "scenario", po::value<std::string>()->default_value(std::string(SIM_SOURCE_DIR) + "/config/simulator/scenarios/match.scn"),
      "the match scenario")(
      "half", po::value<double>()->default_value(15), "seconds of PLAYING a half")(
      "players", po::value<int>()->default_value(3), "players a team")(
      "modes", po::value<std::string>()->default_value("on,perfect"),
      "comma-separated camera modes to run: on (the selected camera rendered), both, perfect, off");
  return sim::bench::runBench("match_bench", argc, argv, desc, [&](const po::variables_map& vm, const sim::SimConfig& config) {
    const double half = vm["half"].as<double>();
    const int players = vm["players"].as<int>();
    if (!(half > 0 && half <= 600)) throw std::invalid_argument("--half must be in (0, 600] s");
    if (players < 1 || players > 5) throw std::invalid_argument("--players must be 1..5");
    std::printf("match_bench: %d v %d, halves of %.0f s PLAYING, lockstep; load average %s\n", players, players, half,
                sim::bench::loadAverage().c_str());
    std::stringstream modes(vm["modes"].as<std::string>());
    int n = 0;
    for (std::string mode; std::getline(modes, mode, ',');) {
      sim::Scenario sc = sim::loadScenario(vm["scenario"].as<std::string>());
      if (!sc.match) throw std::invalid_argument(sc.path + ": no [match] section");
      if (!sim::setCameras(sc, mode)) throw std::invalid_argument("--modes: '" + mode + "' is not on, both, perfect or off");
      sim::MatchRules& r = sc.match->rules;
      r.halfS = half;
      r.playersPerTeam = players;
      sc.duration = 2 * (r.halfS + r.initialS + r.readyS + r.setS) + r.halftimeS + 10;
      const sim::SimulationOptions o =
          sim::bench::quietRun("mbench" + std::to_string(::getpid()) + "-" + std::to_string(n++), "rs-match-bench-");
      const double self0 = cpuSeconds(RUSAGE_SELF), kids0 = cpuSeconds(RUSAGE_CHILDREN);
      sim::Simulation s(config, sc, o);
      const sim::SimulationSummary res = s.run();
      const double self = cpuSeconds(RUSAGE_SELF) - self0, kids = cpuSeconds(RUSAGE_CHILDREN) - kids0;
      std::uint64_t frames = 0, missed = 0;
      for (const auto& rs : res.robots) frames += rs.cameraFrames, missed += rs.status.counters.missedCycles;
      const double target = mode == "perfect" ? 5.0 : mode == "on" ? 0.5 : 0;
      std::printf("  cameras %-8s %7.1f s simulated in %7.1f s wall: %5.2fx real time (CPU: simulator %.1f s, "
                  "runswifts %.1f s; %.0f frames/s); %s",
                  mode.c_str(), res.simulatedSeconds, res.wallSeconds, res.simulatedSeconds / res.wallSeconds, self, kids,
                  frames / res.wallSeconds, s.match()->finished() ? "finished" : "NOT finished");
      if (target > 0) std::printf("  (target >= %.1fx)", target);
      if (missed) std::printf("  [%llu missed cycles]", static_cast<unsigned long long>(missed));
      std::printf("\n");
      std::fflush(stdout);
    }
    return 0;
  });
}
