// Motion in the simulator (SimRig: runswift's generator tree in lockstep with the MuJoCo
// world): only facts that hold with margin whatever the tuning, the figures themselves are
// motion_scenarios' (utils/motion).
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "SimRig.hpp"
#include "SimWorld.hpp"
#include "WorldSetup.hpp"
#include "motion/generator/ActionGenerator.hpp"
#include "motion/generator/DistributedGenerator.hpp"
#include "motion/generator/FallGuardGenerator.hpp"
#include "motion/generator/Poses.hpp"
#include "motion/generator/StandGenerator.hpp"
#include "motion/walk/KickGenerator.hpp"
#include "MotionRequests.hpp"

using namespace motiontools;
using Body = ActionCommand::Body;
using motiontest::displacement;
using motiontest::request;

namespace {

}  // namespace

TEST(SimMotion, UprightAfterAShortFastWalkAndStop) {
  RigOptions o;
  SimRig rig(o);
  rig.run(request(Body::STAND), 1.0);
  const sim::ObjectTruth a = rig.truth();
  rig.run(request(Body::FAST, 60, 0, 0), 6.0);
  rig.run(request(Body::STAND), 3.0);
  motiontest::expectUprightAndMovedForward(rig.fallen(), a, rig.truth(), 500, "6 s of walking forward");
  EXPECT_FALSE(rig.fastWalk().isActive()) << "the walk stopped when asked to stand";
}

// Odometry (§6.8.1 step 12) has the sign of the motion the ground truth shows, per component.
TEST(SimMotion, OdometrySignsAgreeWithGroundTruth) {
  struct Case {
    double f, l, t;
  } cases[] = {{50, 0, 0}, {-30, 0, 0}, {0, 25, 0}, {0, -25, 0}, {0, 0, 0.3}, {0, 0, -0.3}};
  for (const Case& c : cases) {
    RigOptions o;
    o.x = c.f < 0 ? 1000 : -1000;
    SimRig rig(o);
    rig.run(request(Body::STAND), 1.0);
    rig.resetOdometry();
    const sim::ObjectTruth a = rig.truth();
    double turned = 0, last = a.heading;
    rig.run(request(Body::FAST, c.f, c.l, c.t), 4.0, [&] {
      turned += std::remainder(rig.truth().heading - last, 2 * M_PI);
      last = rig.truth().heading;
      return false;
    });
    const sim::ObjectTruth b = rig.truth();
    ASSERT_FALSE(rig.fallen()) << c.f << " " << c.l << " " << c.t;
    double fx, fy;
    displacement(a, b, fx, fy);
    const Odometry& odo = rig.odometry();
    const std::string what = "forward " + std::to_string(c.f) + " left " + std::to_string(c.l) + " turn " +
                             std::to_string(c.t);
    if (c.f != 0) {
      EXPECT_GT(fx * c.f, 0) << what;
      EXPECT_GT(odo.forward * c.f, 0) << what;
      EXPECT_NEAR(odo.forward, fx, 0.5 * std::abs(fx)) << what;
    }
    if (c.l != 0) {
      EXPECT_GT(fy * c.l, 0) << what;
      EXPECT_GT(odo.left * c.l, 0) << what;
      EXPECT_NEAR(odo.left, fy, 0.5 * std::abs(fy)) << what;
    }
    if (c.t != 0) {
      EXPECT_GT(turned * c.t, 0) << what;
      EXPECT_GT(odo.turn * c.t, 0) << what;
      EXPECT_NEAR(odo.turn, turned, 0.5 * std::abs(turned)) << what;
    }
  }
}

// Issue 16: walk.fast.slipturnspot is the turn slip on the spot and blends into slipturn once
// the step is walkmm long; walk.fast.slipbackward is the forward slip walking backwards. Only
// the odometry changes (the same lockstep walk), so the ratios are the factors'.
TEST(SimMotion, OdometrySlipOnTheSpotAndBackwards) {
  auto odometry = [](double f, double t, float spot, float back) {
    RigOptions o;
    o.walk.fast.slipTurnSpot = spot;
    o.walk.fast.slipBackward = back;
    o.x = f < 0 ? 1000 : -1000;
    SimRig rig(o);
    rig.run(request(Body::STAND), 1.0);
    rig.resetOdometry();
    rig.run(request(Body::FAST, f, 0, t), 3.0);
    EXPECT_FALSE(rig.fallen());
    return rig.odometry();
  };
  const float slipTurn = RigOptions{}.walk.fast.slipTurn, slipForward = RigOptions{}.walk.fast.slipForward;
  // On the spot: the whole turn at the spot slip.
  const Odometry spot0 = odometry(0, 0.3, 0, 0), spot = odometry(0, 0.3, 0.45f, 0);
  ASSERT_GT(std::abs(spot0.turn), 0.5);
  EXPECT_NEAR(spot.turn / spot0.turn, 0.45 / slipTurn, 0.01);
  // An arc at 40 mm/step: slipturn once the step is 20 mm or more (at most its start from
  // standing, if the step ramps up, is the blend; in the rig it does not lower it measurably).
  const Odometry arc0 = odometry(40, 0.15, 0, 0), arc = odometry(40, 0.15, 0.45f, 0);
  ASSERT_GT(std::abs(arc0.turn), 0.3);
  EXPECT_GT(arc.turn / arc0.turn, 0.85);
  EXPECT_LE(arc.turn / arc0.turn, 1.0 + 1e-6);
  // Backwards at the backward slip, forwards untouched by it.
  const Odometry back0 = odometry(-30, 0, 0, 0), back = odometry(-30, 0, 0, 1.2f);
  ASSERT_LT(back0.forward, -100);
  EXPECT_NEAR(back.forward / back0.forward, 1.2 / slipForward, 0.02);
  const Odometry fwd0 = odometry(50, 0, 0, 0), fwd = odometry(50, 0, 0, 1.2f);
  EXPECT_FLOAT_EQ(fwd.forward, fwd0.forward);
}

// A push that fells the robot: the fall guard goes limp, then starts the get-up for the side
// it lies on (whether the script then succeeds is motion_scenarios getup's figure).
TEST(SimMotion, AFallTriggersTheRightGetup) {
  for (const bool front : {true, false}) {
    sim::SimConfig config = sim::loadSimulatorConfig(sim::defaultConfigPath());
    sim::RobotSetup r;
    r.pose.angles = poses::stand();
    r.pose.stiffnesses.fill(1.0f);
    sim::SimWorld w(config, {r});
    w.placeBall(3500, 2500);
    auto d = std::make_unique<DistributedGenerator>();
    DistributedGenerator* dist = d.get();
    d->set(Body::STAND, std::make_shared<StandGenerator>(500.0f, 0.5f, 1.0f));
    const std::string dir = defaultPosDir();
    d->set(Body::GETUP_FRONT, std::make_shared<ActionGenerator>("front", loadPosFile(dir + "/getupFront.pos")), true);
    d->set(Body::GETUP_BACK, std::make_shared<ActionGenerator>("back", loadPosFile(dir + "/getupBack.pos")), true);
    FallGuardGenerator guard(std::move(d));
    bool wentLimp = false;
    Body::ActionType firstGetup = Body::NONE;
    for (int i = 0; i < 500; ++i) {
      if (i == 100) w.push(0, {front ? 4.0 : -4.0, 0, 0}, 0.1);
      Odometry odo;
      w.command(0, guard.makeJoints(request(Body::STAND), w.sensors(0), odo));
      w.step10ms();
      if (dist->current() == Body::DEAD) wentLimp = true;
      if (firstGetup == Body::NONE && (dist->current() == Body::GETUP_FRONT || dist->current() == Body::GETUP_BACK))
        firstGetup = dist->current();
    }
    EXPECT_TRUE(wentLimp) << (front ? "front" : "back");
    EXPECT_EQ(firstGetup, front ? Body::GETUP_FRONT : Body::GETUP_BACK);
    EXPECT_GE(guard.falls(), 1u);
  }
}

// The forward kick (§6.10) sends a ball placed at its spot forwards, and the robot stays up.
TEST(SimMotion, ForwardKickMovesTheBallForward) {
  RigOptions o;
  o.x = -2000;
  SimRig rig(o);
  rig.run(request(Body::STAND), 1.0);
  const sim::ObjectTruth r = rig.truth();
  const auto spot = walk::KickGenerator::ballSpot(walk::KickGenerator::Kind::ForwardRight);
  rig.placeBallInRobotFrame(spot[0], spot[1]);
  rig.run(request(Body::STAND), 0.2);
  const sim::ObjectTruth b0 = rig.world().groundTruth().at("ball");
  int ticks = 0;
  rig.run(request(Body::KICK, spot[0], spot[1], 0, 1), 6.0, [&] { return ++ticks > 10 && !rig.tree().isActive(); });
  rig.run(request(Body::STAND), 4.0);
  const sim::ObjectTruth b1 = rig.world().groundTruth().at("ball");
  EXPECT_FALSE(rig.fallen());
  double fx, fy;
  sim::ObjectTruth frame = r;
  frame.x = b0.x, frame.y = b0.y;
  displacement(frame, b1, fx, fy);
  EXPECT_GT(fx, 500) << "the ball rolled forward";
  EXPECT_LT(std::abs(fy), 0.35 * fx) << "within 20 degrees of straight ahead";
}
