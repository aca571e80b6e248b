// simworld_bench: how fast the simulator runs on this machine, in simulated seconds per wall
// second (issue 4's targets: at least 5x real time for one robot without cameras, at least
// 0.5x for one robot with both cameras at 30 frames/s). Prints figures; asserts nothing.
//
//   simworld_bench [--seconds-scale 1] [--physics-profile]
//
// --physics-profile: where a 6-robot cycle's physics time goes, from MuJoCo's own stage timers
// (mjcb_time), and the solver's work per step (constraints, contacts, iterations).
#include <mujoco/mujoco.h>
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

double monotonicSeconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

// MuJoCo's stage timers over a 6-robot stand, microseconds per 10 ms cycle.
void physicsProfile(const sim::SimConfig& config, double seconds) {
  mjcb_time = [] { return static_cast<mjtNum>(monotonicSeconds() * 1e6); };
  sim::SimWorld world(config, sim::kickOffSetups(6));
  const JointValues stand = sim::standPose(1.0f);
  for (int c = 0; c < 100; ++c) {  // settle: the feet find the carpet
    for (int r = 0; r < 6; ++r) world.command(r, stand);
    world.step10ms();
  }
  mjData* d = world.data();
  for (int t = 0; t < mjNTIMER; ++t) d->timer[t] = {0, 0};
  const auto cycles = static_cast<long>(seconds * 100);
  double nefc = 0, ncon = 0, iters = 0;
  long steps = 0;
  const double wall0 = monotonicSeconds();
  for (long c = 0; c < cycles; ++c) {
    for (int r = 0; r < 6; ++r) world.command(r, stand);
    world.step10ms();
    nefc += d->nefc, ncon += d->ncon, iters += d->solver_iter, ++steps;
  }
  const double perCycle = 1.0 / static_cast<double>(cycles);
  const double wallUs = (monotonicSeconds() - wall0) * 1e6 * perCycle;
  std::printf("physics profile, 6 robots standing, %.0f s (us per 10 ms cycle; calls per cycle):\n", seconds);
  std::printf("  step10ms in all %8.1f us\n", wallUs);
  const std::pair<int, const char*> stages[] = {
      {mjTIMER_STEP, "mj_step"},          {mjTIMER_FORWARD, "mj_forward"},
      {mjTIMER_POSITION, " position"},     {mjTIMER_POS_KINEMATICS, "  kinematics"},
      {mjTIMER_POS_INERTIA, "  inertia"},   {mjTIMER_POS_COLLISION, "  collision"},
      {mjTIMER_POS_MAKE, "  make constraints"}, {mjTIMER_POS_PROJECT, "  project constraints"},
      {mjTIMER_VELOCITY, " velocity"},     {mjTIMER_ACTUATION, " actuation"},
      {mjTIMER_ACCELERATION, " acceleration"}, {mjTIMER_CONSTRAINT, " constraint solver"}};
  for (const auto& [t, name] : stages)
    std::printf("  %-22s %8.1f us  %5.1f calls\n", name, d->timer[t].duration * perCycle, d->timer[t].number * perCycle);
  std::printf("  at a cycle's end: %.0f constraint rows, %.0f contacts, %.1f solver iterations\n", nefc / steps,
              ncon / steps, iters / steps);
  mjcb_time = nullptr;
}

}  // namespace

int main(int argc, char** argv) {
  po::options_description desc("simworld_bench options");
  sim::bench::loopOptions(desc)("physics-profile", boost::program_options::bool_switch(),
                                "only print where a 6-robot cycle's physics time goes (MuJoCo's stage timers)");
  return sim::bench::runBench("simworld_bench", argc, argv, desc, [&](const po::variables_map& vm, const sim::SimConfig& config) {
    const double k = vm["seconds-scale"].as<double>();
    if (vm["physics-profile"].as<bool>()) {
      std::printf("simworld_bench: load average %s\n", sim::bench::loadAverage().c_str());
      physicsProfile(config, 5 * k);
      return 0;
    }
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
    return 0;
  });
}
