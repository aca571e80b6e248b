// Issue 16: motion under the simulator's realistic profile (40 ms latency, the motors'
// torque-speed line, backlash, gear friction, sensor errors) on the nominal robot. Loose
// bounds: variation_bench gives the figures over 10 randomised robots (utils/motion/README.md).
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "GetupTrial.hpp"
#include "MotionRequests.hpp"
#include "SimConfig.hpp"
#include "SimRig.hpp"
#include "WorldSetup.hpp"

using namespace motiontools;
using Body = ActionCommand::Body;
using motiontest::request;

namespace {

sim::SimConfig realistic() {
  sim::SimConfig c = sim::loadSimulatorConfig(sim::defaultConfigPath());
  sim::applyProfile(c, "realistic");
  return c;
}

// The get-up trials of both tests below: the nominal robot pushed onto its front or back in
// scenarioConditions' first 2 conditions, under the realistic profile, 20 s each to stand.
std::vector<TrialResult> realisticGetups(bool front) {
  const GetupScripts scripts = loadGetupScripts(defaultPosDir());
  std::vector<TrialResult> out;
  for (const TrialCondition& c : scenarioConditions(1, 2, front)) {
    TrialOptions t;
    t.config = realistic();
    t.timeout = 20;
    out.push_back(runGetupTrial(scripts, c, t));
  }
  return out;
}

}  // namespace

// FastWalk's defaults (lift 24 mm, 80 mm/step) at full step: 34.6 cm/s median over the 10
// robots in variation_bench; the old 14 mm / 70 mm/step made 3 of 10 fall.
TEST(RealisticMotion, FastWalkAtFullStepStaysUp) {
  RigOptions o;
  o.config = realistic();
  SimRig rig(o);
  rig.run(request(Body::STAND), 1.0);
  rig.run(request(Body::FAST, o.walk.fast.maxForwardMm, 0, 0), 2.0);
  const double x0 = rig.truth().x;
  rig.run(request(Body::FAST, o.walk.fast.maxForwardMm, 0, 0), 4.0, [&] { return rig.fallen(); });
  ASSERT_FALSE(rig.fallen());
  const double speed = (rig.truth().x - x0) / 4.0 / 1000;
  std::printf("realistic FastWalk at %.0f mm/step: %.3f m/s\n", o.walk.fast.maxForwardMm, speed);
  EXPECT_GT(speed, 0.25);
}

// getupFront.pos, re-tuned for the realistic profile (holds until the joints arrive).
TEST(RealisticMotion, FrontGetupStandsTheNominalRobotUp) {
  int stood = 0;
  for (const TrialResult& r : realisticGetups(true)) stood += r.stood;
  EXPECT_GE(stood, 1);
}

// getupBack.pos (issue 16): a roll onto the front, then the guard's front get-up. The sit-up
// and tuck it replaced stood 0 of 20 on every robot under this profile; the roll stands 20 of
// 20 on each of variation_bench's 10 robots (utils/motion/README.md, *The back get-up: a
// roll*). The script ends face down, so standing means the roll worked and the guard's front
// get-up followed.
TEST(RealisticMotion, BackGetupRollsOverAndStandsTheNominalRobotUp) {
  int stood = 0;
  for (const TrialResult& r : realisticGetups(false)) {
    EXPECT_EQ(r.landed, -1);  // the push laid it on its back
    stood += r.stood;
  }
  EXPECT_GE(stood, 1);
}
