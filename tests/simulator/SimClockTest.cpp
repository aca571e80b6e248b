// One clock, injected (issues 12 and 13): runswift in the simulator runs on the DCM clock
// (motion.clock=dcm), so Perception without cameras ticks 30 times a second of simulated time
// whether the simulation runs at real time or many times faster (lockstep, no cameras: ~20x).
// The figures come from runswift's exit summary ("clock: dcm, S s of it; perception N cycles,
// R per second of it"). How fast the lockstep run went is printed, never asserted; so is the exact
// real-time rate, which depends on the machine's speed (only loosely bounded).
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <sstream>

#include "SimLoopSupport.hpp"
#include "../support/TextFile.hpp"

namespace {

struct ClockFigures {
  double clockSeconds = 0, perSecond = 0;
  long cycles = 0, holdsGivenUp = -1;
  double wallSeconds = 0, simulatedSeconds = 0;
};

ClockFigures runStand(sim::ClockMode clock, double seconds, const std::string& tag) {
  sim::Scenario sc = simloop::scenario("stand.scn");  // no cameras
  sc.duration = seconds;
  sc.clock = clock;
  const sim::SimulationOptions o = simloop::options(tag);
  sim::Simulation s(simloop::config(), sc, o);
  const sim::SimulationSummary r = s.run();
  ClockFigures f;
  f.wallSeconds = r.wallSeconds;
  f.simulatedSeconds = r.simulatedSeconds;
  const std::string out = testsupport::readText(o.runDir + "/robot0/runswift.out");
  // sscanf, not std::regex: GCC 12's <regex> trips -Werror=maybe-uninitialized in the ASan build.
  const std::size_t at = out.find("clock: dcm, ");
  if (at == std::string::npos ||
      std::sscanf(out.c_str() + at, "clock: dcm, %lf s of it; perception %ld cycles, %lf per second of it; lockstep holds given up %ld",
                  &f.clockSeconds, &f.cycles, &f.perSecond, &f.holdsGivenUp) != 4) {
    ADD_FAILURE() << "no clock line in " << o.runDir << "/robot0/runswift.out:\n" << out;
  }
  return f;
}

TEST(SimClock, PerceptionTicksThirtyTimesASimulatedSecondInLockstepAsInRealTime) {
  const ClockFigures fast = runStand(sim::ClockMode::Lockstep, 20, "clockls");
  const ClockFigures real = runStand(sim::ClockMode::RealTime, 4, "clockrt");
  std::printf("lockstep: %.1f s simulated in %.2f s wall (%.1fx real time): perception %ld cycles in %.2f s "
              "of the DCM clock, %.2f a second, %ld holds given up\n",
              fast.simulatedSeconds, fast.wallSeconds, fast.simulatedSeconds / std::max(fast.wallSeconds, 1e-6),
              fast.cycles, fast.clockSeconds, fast.perSecond, fast.holdsGivenUp);
  std::printf("real time: %.1f s simulated in %.2f s wall: perception %ld cycles in %.2f s, %.2f a second\n",
              real.simulatedSeconds, real.wallSeconds, real.cycles, real.clockSeconds, real.perSecond);
  // Lockstep holds the simulation for every tick: exactly one tick per 33.3 ms of DCM time.
  EXPECT_NEAR(fast.cycles / fast.clockSeconds, 30.0, 0.3);
  EXPECT_EQ(fast.holdsGivenUp, 0);
  // Real time: the simulation is paced by the wall clock and Perception ticks on its own 30 Hz
  // period of the DCM clock, so how many ticks it gets depends on how fast the machine is (27.7 a
  // second under TSan, 30.3 on an idle machine): printed above, and only bounded here. Not much
  // more than 30 a second (one tick per 33.3 ms of the clock; the first ticks and the edges of the
  // count give a few tenths more), and at least a loose fraction of it, so a Perception that does
  // not follow the DCM clock still fails.
  ASSERT_GT(real.clockSeconds, 3.0) << "the DCM clock should have run about 4 s";
  EXPECT_LE(real.cycles / real.clockSeconds, 32.0);
  EXPECT_GE(real.cycles / real.clockSeconds, 15.0);
}

}  // namespace
