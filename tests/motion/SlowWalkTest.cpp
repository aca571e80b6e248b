// SlowWalk (§6.7) and its kicks (§6.10): what holds with margin whatever the tuning. The speeds
// and kick distances are motion_scenarios' figures (utils/motion/README.md), never asserted.
#include <gtest/gtest.h>

#include <cmath>

#include "SimRig.hpp"
#include "motion/generator/Poses.hpp"
#include "motion/walk/SlowWalkGenerator.hpp"
#include "motion/walk/WalkGenerators.hpp"
#include "MotionRequests.hpp"

using namespace motiontools;
using Body = ActionCommand::Body;
using motiontest::displacement;
using motiontest::request;
using walk::SlowWalkGenerator;

namespace {

// Standing sensors with the joints where the generator last put them (no simulator).
SensorValues standingAt(const JointValues& j) {
  SensorValues s;
  s.jointAngles = j.angles;
  s.sensors[body::Sensors::InertialAccZ] = -9.81f;
  for (std::size_t i = body::Sensors::LFootFsrFrontLeft; i <= body::Sensors::RFootFsrRearRight; ++i)
    s.sensors[i] = 0.6f;
  return s;
}

}  // namespace

// §6.7 "statically balanced": on one foot the commanded joints put the CoM over that foot
// (inside its sole, near the configured spot), every tick, whatever the swing leg does.
TEST(SlowWalk, TheCommandedCentreOfMassIsOverTheSupportFootOnOneLeg) {
  SlowWalkGenerator g;
  SensorValues s;
  s.jointAngles = poses::stand();
  Odometry odo;
  int singleSupport = 0, phasesSeen = 0;
  SlowWalkGenerator::Phase last = g.phase();
  for (int i = 0; i < 1500; ++i) {
    const JointValues j = g.makeJoints(request(Body::SLOW, 50, 0, 0, 0.0f), s, odo);
    s = standingAt(j);
    if (g.phase() != last) ++phasesSeen, last = g.phase();
    const bool oneFoot = g.phase() == SlowWalkGenerator::Phase::Lift || g.phase() == SlowWalkGenerator::Phase::Move ||
                         g.phase() == SlowWalkGenerator::Phase::Lower;
    if (!oneFoot) continue;
    ++singleSupport;
    // The sole runs from 60 mm behind the ankle to 100 mm ahead, 44 mm either side.
    EXPECT_GT(g.comInSupport().x(), -40) << i;
    EXPECT_LT(g.comInSupport().x(), 60) << i;
    EXPECT_LT(std::abs(g.comInSupport().y()), 30) << i;
  }
  EXPECT_GT(singleSupport, 200);
  EXPECT_GT(phasesSeen, 8) << "the abstract phases cycle (Fig 6.7)";
  EXPECT_GT(g.steps(), 3u);
  EXPECT_GT(odo.forward, 100) << "odometry follows the stance foot forward";
  EXPECT_EQ(g.legs().unreachable(), 0u);
}

// A request for nothing, or a stop, ends with the feet together and the generator inactive.
TEST(SlowWalk, StopsWithTheFeetTogether) {
  SlowWalkGenerator g;
  SensorValues s;
  s.jointAngles = poses::stand();
  Odometry odo;
  for (int i = 0; i < 600; ++i) s = standingAt(g.makeJoints(request(Body::SLOW, 50, 20, 0.1, 0.0f), s, odo));
  EXPECT_TRUE(g.isActive());
  g.stop();
  for (int i = 0; i < 1200 && g.isActive(); ++i) s = standingAt(g.makeJoints(request(Body::STAND), s, odo));
  EXPECT_FALSE(g.isActive());
  EXPECT_NEAR(g.stance().left.x, 0, 1e-6);
  EXPECT_NEAR(g.stance().right.y, 0, 1e-6);
}

// WALK is the configured walk: with motion.walk = Slow the tree serves it with SlowWalk, and
// WALK's power (a walk's speed knob) never kicks.
TEST(SlowWalk, ServesSlowAndTheConfiguredWalk) {
  walk::WalkConfig c;
  c.walk = "Slow";
  std::shared_ptr<Generator> slow, walkGen, fast;
  for (const walk::WalkSlot& s : walk::makeWalkGenerators(c)) {
    if (s.action == Body::SLOW) slow = s.generator;
    if (s.action == Body::WALK) walkGen = s.generator;
    if (s.action == Body::FAST) fast = s.generator;
  }
  ASSERT_TRUE(slow);
  EXPECT_EQ(slow, walkGen);
  EXPECT_NE(fast, walkGen);
  EXPECT_TRUE(std::dynamic_pointer_cast<SlowWalkGenerator>(slow));
  c.walk = "Fast";
  for (const walk::WalkSlot& s : walk::makeWalkGenerators(c)) {
    if (s.action == Body::WALK) {
      EXPECT_FALSE(std::dynamic_pointer_cast<SlowWalkGenerator>(s.generator));
    }
  }
}

// In the simulator: a short SlowWalk forward keeps the robot upright and moves it forward,
// and asking to stand stops it.
TEST(SlowWalkSim, UprightAfterAShortWalkForwardAndStops) {
  RigOptions o;
  SimRig rig(o);
  rig.run(request(Body::STAND), 1.0);
  const sim::ObjectTruth a = rig.truth();
  rig.run(request(Body::SLOW, 50, 0, 0, 0.0f), 12.0);
  EXPECT_FALSE(rig.fallen());
  rig.run(request(Body::STAND), 5.0, [&] { return !rig.tree().isActive(); });
  rig.run(request(Body::STAND), 1.0);
  motiontest::expectUprightAndMovedForward(rig.fallen(), a, rig.truth(), 100, "12 s of SlowWalk forward");
}

// WALK with motion.walk = Slow and power 1 walks (slowly: far less than FastWalk's 2 m in
// those 8 s) and does not kick.
TEST(SlowWalkSim, TheConfiguredSlowWalkWalksOnWalk) {
  RigOptions o;
  o.walk.walk = "Slow";
  SimRig rig(o);
  rig.run(request(Body::STAND), 1.0);
  const sim::ObjectTruth a = rig.truth();
  rig.run(request(Body::WALK, 50, 0, 0, 1.0f), 8.0);
  const sim::ObjectTruth b = rig.truth();
  EXPECT_FALSE(rig.fallen());
  double fx, fy;
  displacement(a, b, fx, fy);
  EXPECT_GT(fx, 50);
  EXPECT_LT(fx, 800);
}

// §6.10: SLOW with power > 0.01 kicks: the ball in front of the right foot moves forward.
TEST(SlowWalkSim, SlowWithPowerKicksTheBallForward) {
  RigOptions o;
  o.x = -2000;
  SimRig rig(o);
  rig.run(request(Body::STAND), 1.0);
  const sim::ObjectTruth r = rig.truth();
  rig.world().placeBall(r.x + 135, r.y - 60);
  rig.run(request(Body::STAND), 0.2);
  const double x0 = rig.world().groundTruth().at("ball").x;
  int ticks = 0;
  rig.run(request(Body::SLOW, 135, -60, 0, 1.0f), 8.0, [&] { return ++ticks > 10 && !rig.tree().isActive(); });
  rig.run(request(Body::STAND), 4.0);
  EXPECT_FALSE(rig.fallen());
  EXPECT_GT(rig.world().groundTruth().at("ball").x - x0, 300);
}

// §6.10.2: SLOW with power and a direction behind (|turn| >= 135 deg) kicks backward: the
// robot steps past the ball, the heel sweeps it back, and the robot stands on both feet again
// (still upright 3 s after the kick ends), at full and at half power (the sweep's period with
// a floor). In the simulator the ball rolls 0.9-1.7 m; 0.3 m is the margin asserted.
TEST(SlowWalkSim, SlowWithPowerBehindKicksTheBallBackwardAndStaysUp) {
  for (const float power : {1.0f, 0.5f}) {
    SCOPED_TRACE(power);
    RigOptions o;
    o.x = 2000;
    SimRig rig(o);
    rig.run(request(Body::STAND), 1.0);
    const sim::ObjectTruth r = rig.truth();
    const Eigen::Vector2d spot = SlowWalkGenerator::backwardBallSpot(true);
    const double c = std::cos(r.heading), s = std::sin(r.heading);
    rig.placeBallInRobotFrame(spot.x(), spot.y());
    rig.run(request(Body::STAND), 0.2);
    const sim::ObjectTruth b0 = rig.world().groundTruth().at("ball");
    int ticks = 0;
    rig.run(request(Body::SLOW, spot.x(), spot.y(), 3.14159, power), 15.0,
            [&] { return ++ticks > 10 && !rig.tree().isActive(); });
    EXPECT_FALSE(rig.tree().isActive()) << "the kick ends with the feet together";
    rig.run(request(Body::STAND), 3.0);
    EXPECT_FALSE(rig.fallen());
    EXPECT_GT(rig.truth().z, 250);
    const sim::ObjectTruth b1 = rig.world().groundTruth().at("ball");
    // The ball's travel in the robot's frame at the kick.
    const double dx = b1.x - b0.x, dy = b1.y - b0.y;
    const double fx = dx * c + dy * s, fy = -dx * s + dy * c;
    EXPECT_LT(fx, -300) << "the ball goes backward";
    EXPECT_LT(std::abs(fy), std::abs(fx)) << "within 45 deg of straight back";
  }
}
