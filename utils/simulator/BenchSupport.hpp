// What the simulator's benchmarks (simworld_bench, simulator_loop_bench, match_bench) share:
// their main (runBench), CPU time, the load average every figure is printed with, and the
// options of a quiet lockstep run with this build's libagent.so and runswift (SIM_DEFAULT_AGENT / SIM_DEFAULT_RUNSWIFT /
// SIM_SOURCE_DIR, which sim_binaries() in this folder's CMakeLists.txt defines).
#pragma once

#include <sys/resource.h>

#include <boost/program_options.hpp>
#include <exception>
#include <fstream>
#include <iostream>
#include <string>

#include "SimConfig.hpp"
#include "WorldSetup.hpp"
#include "utils/options.hpp"

#ifdef SIM_DEFAULT_RUNSWIFT
#include "Simulation.hpp"
#endif

namespace sim::bench {

// A bench's main once its options are described: the command line (options::
// parseToolCommandLine: --help, bad options), the --config file, then body(vm, config), whose
// value is the exit code; an exception ends it with "<program>: <what>" and exit code 1.
template <typename Body>
int runBench(const char* program, int argc, char** argv, const boost::program_options::options_description& desc,
             Body body) {
  boost::program_options::variables_map vm;
  if (const auto exit = options::parseToolCommandLine(program, argc, argv, desc, vm)) return *exit;
  try {
    const SimConfig config = loadSimulatorConfig(vm["config"].as<std::string>());
    return body(vm, config);
  } catch (const std::exception& e) {
    std::cerr << program << ": " << e.what() << '\n';
    return 1;
  }
}

// CPU seconds used by this process (all its threads: llvmpipe renders on several) or, with
// RUSAGE_CHILDREN, by its waited-for children (the runswifts): on a shared machine the wall figure
// depends on the neighbours, the CPU one much less.
inline double cpuSeconds(int who = RUSAGE_SELF) {
  rusage u{};
  getrusage(who, &u);
  return u.ru_utime.tv_sec + u.ru_stime.tv_sec + (u.ru_utime.tv_usec + u.ru_stime.tv_usec) / 1e6;
}

// The 1, 5 and 15 minute load averages, as /proc/loadavg gives them.
inline std::string loadAverage() {
  std::string load;
  std::getline(std::ifstream("/proc/loadavg"), load);
  return load.substr(0, 14);
}

// The options simworld_bench and simulator_loop_bench share: --config (the simulator settings
// file) and --seconds-scale (every case's simulated time multiplied); add_options() goes on
// from what this returns.
inline boost::program_options::options_description_easy_init loopOptions(
    boost::program_options::options_description& desc) {
  namespace po = boost::program_options;
  return desc.add_options()("help,h", "print the options and exit")(
      "config", po::value<std::string>()->default_value(sim::defaultConfigPath()), "simulator settings file")(
      "seconds-scale", po::value<double>()->default_value(1.0), "multiply every run's simulated time");
}

// One case of those two: `robots` robots with `cameras` cameras rendered each, for `seconds` of
// simulated time, and the speed-up it should reach (x real time; 0: no target).
struct LoopCase {
  const char* name;
  int robots;
  int cameras;
  double seconds;
  double target;
};

#ifdef SIM_DEFAULT_RUNSWIFT
// A run of this build's binaries, quiet, in /tmp/<prefix><tag>.
inline SimulationOptions quietRun(const std::string& tag, const std::string& runDirPrefix) {
  SimulationOptions o;
  o.agentLibrary = SIM_DEFAULT_AGENT;
  o.runswift = SIM_DEFAULT_RUNSWIFT;
  o.sourceDir = SIM_SOURCE_DIR;
  o.tag = tag;
  o.runDir = "/tmp/" + runDirPrefix + tag;
  o.verbose = false;
  return o;
}
#endif

}  // namespace sim::bench
