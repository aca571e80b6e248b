// simworld_bench: how fast the simulator runs on this machine, in simulated seconds per wall
// second (issue 4's targets: at least 5x real time for one robot without cameras, at least
// 0.5x for one robot with both cameras at 30 frames/s). Prints figures; asserts nothing.
//
//   simworld_bench [--seconds-scale 1]
#include <sys/resource.h>

#include <boost/program_options.hpp>
#include <chrono>
#include <cstdio>
#include <iostream>

#include "BenchSupport.hpp"
#include "SimWorld.hpp"
#include "WorldSetup.hpp"
#include "utils/options.hpp"

namespace po = boost::program_options;
using sim::bench::cpuSeconds;

namespace {

struct Result {
  double simulated, wall, cpu;
  long frames;
};

// cameras: 0, 1 (the top one: a V3 streams one camera at a time, Camera::select) or 2.
Result run(const sim::SimConfig& config, int robots, int cameras, double seconds) {
  sim::SimWorld world(config, sim::kickOffSetups(robots));
  sim::FrameClock clock(config.camera.fps);
  const JointValues stand = sim::standPose(1.0f);
  long frames = 0;
  if (cameras) world.render(0, sim::Camera::Top);  // the GL context's start-up is not the steady rate
  const auto start = std::chrono::steady_clock::now();
  const double cpuStart = cpuSeconds();
  const auto cycles = static_cast<long>(seconds * 100);
  for (long c = 0; c < cycles; ++c) {
    for (int r = 0; r < robots; ++r) world.command(r, stand);
    world.step10ms();
    if (cameras && clock.due(world.timeUs()))
      for (int r = 0; r < robots; ++r)
        for (int k = 0; k < cameras; ++k) {
          const sim::YuvFrame f = world.render(r, k == 0 ? sim::Camera::Top : sim::Camera::Bottom);
          frames += f.yuyv.empty() ? 0 : 1;
        }
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return {cycles / 100.0, wall, cpuSeconds() - cpuStart, frames};
}

}  // namespace

int main(int argc, char** argv) {
  po::options_description desc("simworld_bench options");
  sim::bench::loopOptions(desc);
  po::variables_map vm;
  if (const auto exit = options::parseToolCommandLine("simworld_bench", argc, argv, desc, vm)) return *exit;
  try {
    const sim::SimConfig config = sim::loadSimulatorConfig(vm["config"].as<std::string>());
    const double k = vm["seconds-scale"].as<double>();
    const sim::bench::LoopCase cases[] = {
        {"1 robot, no cameras", 1, 0, 20 * k, 5.0},
        {"1 robot, 2 cameras at 30 fps", 1, 2, 5 * k, 0.5},
        {"6 robots, no cameras", 6, 0, 5 * k, 0},
        {"6 robots, 12 cameras at 30 fps", 6, 2, 2 * k, 0},
        {"6 robots, 1 camera each at 30 fps", 6, 1, 2 * k, 0}};
    std::printf("simworld_bench: %d MuJoCo steps per 10 ms cycle (%s), %dx%d frames; load average %s\n",
                config.physics.substeps, config.physics.integrator.c_str(), config.camera.width,
                config.camera.height, sim::bench::loadAverage().c_str());
    for (const sim::bench::LoopCase& c : cases) {
      const Result r = run(config, c.robots, c.cameras, c.seconds);
      std::printf("  %-32s %6.2f s simulated in %6.2f s wall: %6.2fx real time (%6.2f sim s per CPU s)", c.name,
                  r.simulated, r.wall, r.simulated / r.wall, r.simulated / r.cpu);
      if (c.cameras) std::printf(", %5.1f frames/s rendered", r.frames / r.wall);
      if (c.target > 0) std::printf("  (target >= %.1fx)", c.target);
      std::printf("\n");
    }
  } catch (const std::exception& e) {
    std::cerr << "simworld_bench: " << e.what() << '\n';
    return 1;
  }
  return 0;
}
