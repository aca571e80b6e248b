// simulator_loop_bench: how fast the whole loop runs on this machine, in simulated seconds per
// wall second: the simulator, libagent.so and one real runswift process per robot, lockstep
// (issue 4's targets: at least 5x real time for one robot without cameras, at least 0.5x for one
// robot with both cameras at 30 frames/s). simworld_bench measures the world alone. Prints
// figures; asserts nothing.
//
//   simulator_loop_bench [--seconds-scale 1] [--six]
#include <sys/resource.h>

#include <boost/program_options.hpp>
#include <cstdio>
#include <iostream>

#include "BenchSupport.hpp"
#include "Simulation.hpp"
#include "WorldSetup.hpp"
#include "utils/options.hpp"

namespace po = boost::program_options;
using sim::bench::cpuSeconds;

namespace {


sim::Scenario scenario(int robots, bool cameras, double seconds) {
  sim::Scenario s;
  s.path = "(simulator_loop_bench)";
  s.duration = seconds;
  s.clock = sim::ClockMode::Lockstep;
  s.cameras = cameras;
  for (int i = 0; i < robots; ++i) {
    sim::ScenarioRobot r;
    r.team = i % 2 ? sim::Team::Blue : sim::Team::Red;
    r.player = i / 2 + 1;
    r.x = (i % 2 ? 1 : -1) * (600.0 + 700.0 * (i / 2));
    r.y = (i / 2 - 1) * 900.0;
    r.headingDeg = i % 2 ? 180 : 0;
    s.robots.push_back(r);
  }
  return s;
}

}  // namespace

int main(int argc, char** argv) {
  po::options_description desc("simulator_loop_bench options");
  sim::bench::loopOptions(desc)("six", po::bool_switch(), "also 6 robots (6 runswift processes), without and with cameras");
  return sim::bench::runBench("simulator_loop_bench", argc, argv, desc, [&](const po::variables_map& vm, const sim::SimConfig& config) {
    const double k = vm["seconds-scale"].as<double>();
    using Case = sim::bench::LoopCase;  // cameras: 0 or 2 a robot
    std::vector<Case> cases = {{"1 robot, no cameras", 1, 0, 20 * k, 5.0},
                               {"1 robot, 2 cameras at 30 fps", 1, 2, 5 * k, 0.5}};
    if (vm["six"].as<bool>()) {
      cases.push_back({"6 robots, no cameras", 6, 0, 5 * k, 0});
      cases.push_back({"6 robots, 12 cameras at 30 fps", 6, 2, 2 * k, 0});
    }
    std::printf("simulator_loop_bench: simulator + libagent.so + runswift per robot, lockstep; %d MuJoCo steps per "
                "cycle (%s); load average %s\n",
                config.physics.substeps, config.physics.integrator.c_str(), sim::bench::loadAverage().c_str());
    int n = 0;
    for (const Case& c : cases) {
      const sim::SimulationOptions o =
          sim::bench::quietRun("bench" + std::to_string(::getpid()) + "-" + std::to_string(n++), "rs-loop-bench-");
      const double self0 = cpuSeconds(RUSAGE_SELF), kids0 = cpuSeconds(RUSAGE_CHILDREN);
      sim::Simulation s(config, scenario(c.robots, c.cameras > 0, c.seconds), o);
      const sim::SimulationSummary r = s.run();
      const double self = cpuSeconds(RUSAGE_SELF) - self0, kids = cpuSeconds(RUSAGE_CHILDREN) - kids0;
      std::uint64_t missed = 0, frames = 0;
      int fallen = 0;
      for (const auto& rs : r.robots) {
        missed += rs.status.counters.missedCycles;
        frames += rs.cameraFrames;
        fallen += rs.everFallen ? 1 : 0;
      }
      std::printf("  %-32s %6.2f s simulated in %6.2f s wall: %6.2fx real time (CPU: simulator %.2f s, runswift %.2f s)",
                  c.name, r.simulatedSeconds, r.wallSeconds, r.simulatedSeconds / r.wallSeconds, self, kids);
      if (c.cameras) std::printf(", %.1f frames/s rendered", frames / r.wallSeconds);
      if (c.target > 0) std::printf("  (target >= %.1fx)", c.target);
      if (missed || fallen) std::printf("  [%llu missed cycles, %d fell]", static_cast<unsigned long long>(missed), fallen);
      std::printf("\n");
      std::fflush(stdout);
    }
    return 0;
  });
}
