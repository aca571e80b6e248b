// The fall reactions (§7.4) in front of the generator tree, and the kick's phases (§6.10).
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "motion/generator/ActionGenerator.hpp"
#include "motion/generator/ClippedGenerator.hpp"
#include "motion/generator/DistributedGenerator.hpp"
#include "motion/generator/FallGuardGenerator.hpp"
#include "motion/generator/Poses.hpp"
#include "motion/generator/StandGenerator.hpp"
#include "motion/walk/KickGenerator.hpp"

using Body = ActionCommand::Body;
namespace S = body::Sensors;

namespace {

ActionCommand::All ask(Body::ActionType t) {
  ActionCommand::All a;
  a.body.actionType = t;
  return a;
}

// Standing (gravity along -z, 5 kg on the feet) or lying on the front/back (gravity along x).
SensorValues posture(float accX, float accZ, float kg) {
  SensorValues s;
  s.jointAngles = poses::stand();
  s.sensors[S::InertialAccX] = accX;
  s.sensors[S::InertialAccZ] = accZ;
  for (std::size_t i = S::LFootFsrFrontLeft; i <= S::RFootFsrRearRight; ++i) s.sensors[i] = kg / 8;
  return s;
}
const SensorValues standing = posture(0, -9.81f, 5);
const SensorValues onFront = posture(9.81f, 0, 0);  // the Nao's accelerometer rises leaning forward
const SensorValues onBack = posture(-9.81f, 0, 0);
SensorValues onSide(float accY) {
  SensorValues s = posture(0, 0, 0);
  s.sensors[S::InertialAccY] = accY;
  return s;
}

std::vector<Keyframe> script(float ms) {
  Keyframe k;
  k.angles = poses::stand();
  k.durationMs = ms;
  return {k};
}

struct Tree {
  DistributedGenerator* d = nullptr;
  std::unique_ptr<FallGuardGenerator> guard;
  Tree() {
    auto dist = std::make_unique<DistributedGenerator>();
    d = dist.get();
    dist->set(Body::STAND, std::make_shared<StandGenerator>(500.0f, 0.5f, 1.0f));
    dist->set(Body::GETUP_FRONT, std::make_shared<ActionGenerator>("front", script(1000)), true);
    dist->set(Body::GETUP_BACK, std::make_shared<ActionGenerator>("back", script(1000)), true);
    guard = std::make_unique<FallGuardGenerator>(std::move(dist));
  }
  void run(const SensorValues& s, int ticks, Body::ActionType asked = Body::STAND) {
    Odometry o;
    for (int i = 0; i < ticks; ++i) guard->makeJoints(ask(asked), s, o);
  }
};

}  // namespace

TEST(FallGuard, PassesTheRequestWhileUpright) {
  Tree t;
  t.run(standing, 50);
  EXPECT_EQ(t.guard->overriding(), Body::NONE);
  EXPECT_EQ(t.d->current(), Body::STAND);
  EXPECT_EQ(t.guard->falls(), 0u);
}

TEST(FallGuard, LyingGoesLimpThenGetsUpTheRightWay) {
  for (const bool front : {true, false}) {
    Tree t;
    t.run(standing, 20);
    t.run(front ? onFront : onBack, 10);
    EXPECT_EQ(t.d->current(), Body::DEAD) << "limp while it comes to rest";
    t.run(front ? onFront : onBack, 40);  // past the 300 ms of lying (§7.4)
    EXPECT_EQ(t.d->current(), front ? Body::GETUP_FRONT : Body::GETUP_BACK);
    EXPECT_EQ(t.guard->getups(), 1u);
    // The script plays to its end even though the robot is upright half-way through it.
    t.run(standing, 50, Body::FAST);
    EXPECT_EQ(t.d->current(), front ? Body::GETUP_FRONT : Body::GETUP_BACK);
    t.run(standing, 100, Body::STAND);
    EXPECT_EQ(t.guard->overriding(), Body::NONE);
    EXPECT_EQ(t.d->current(), Body::STAND) << "behaviour has the robot back";
  }
}

// The Motion thread sees the tree as one Generator (ClippedGenerator outside the guard): what
// the guard runs must come through it, or Perception takes a fall for the walk it asked for
// (MotionBlackboard::activeAction).
TEST(FallGuard, TheWholeTreeReportsWhatTheGuardRuns) {
  Tree t;
  FallGuardGenerator* guard = t.guard.get();
  std::unique_ptr<Generator> tree = std::make_unique<ClippedGenerator>(std::move(t.guard));
  Odometry o;
  for (int i = 0; i < 20; ++i) tree->makeJoints(ask(Body::STAND), standing, o);
  EXPECT_EQ(tree->overriding(), Body::NONE);
  for (int i = 0; i < 10; ++i) tree->makeJoints(ask(Body::STAND), onFront, o);
  EXPECT_EQ(tree->overriding(), Body::DEAD);
  for (int i = 0; i < 40; ++i) tree->makeJoints(ask(Body::STAND), onFront, o);
  EXPECT_EQ(tree->overriding(), Body::GETUP_FRONT);
  EXPECT_EQ(tree->overriding(), guard->overriding());
}

// On a side (the realistic tours: 2 of 10 ended with the robot lying on its side for good, the
// report's "in practice never happened" being 2010's robots): GETUP_BACK, whose roll over the
// right side ends face down, where the front get-up stands it up (getup_tool play --sideways:
// from either side).
TEST(FallGuard, LyingOnASideRollsOverWithTheBackGetup) {
  for (const float accY : {9.81f, -9.81f}) {
    Tree t;
    t.run(standing, 20);
    t.run(onSide(accY), 10);
    EXPECT_EQ(t.d->current(), Body::DEAD) << "limp while it comes to rest";
    t.run(onSide(accY), 40);
    EXPECT_EQ(t.d->current(), Body::GETUP_BACK);
    EXPECT_EQ(t.guard->getups(), 1u);
  }
}

TEST(FallGuard, StillLyingAfterAGetupTriesAgain) {
  Tree t;
  t.run(onFront, 40 + 100);  // lying, the get-up runs its 1 s
  EXPECT_EQ(t.guard->getups(), 1u);
  t.run(onFront, 120);  // finished and still lying: limp for a while, then again
  EXPECT_EQ(t.guard->getups(), 2u);
  EXPECT_EQ(t.d->current(), Body::GETUP_FRONT);
}

TEST(Kick, ForwardKickPlaysItsPhasesAndReturns) {
  walk::KickGenerator k;
  ActionCommand::All a = ask(Body::KICK);
  a.body.forward = 135;
  a.body.left = -60;
  a.body.power = 1;
  Odometry o;
  SensorValues s = standing;
  double swingMax = -1e9, swingMin = 1e9;
  int ticks = 0;
  JointValues j = k.makeJoints(a, s, o);
  EXPECT_EQ(k.kind(), walk::KickGenerator::Kind::ForwardRight);
  while (k.isActive() && ticks < 1000) {
    j = k.makeJoints(a, s, o);
    s.jointAngles = j.angles;
    // The right hip swings the leg back then forward: its pitch spans both sides of the stand.
    swingMax = std::max(swingMax, static_cast<double>(j.angles[body::Joints::RHipPitch]));
    swingMin = std::min(swingMin, static_cast<double>(j.angles[body::Joints::RHipPitch]));
    ++ticks;
  }
  EXPECT_FALSE(k.isActive());
  EXPECT_EQ(k.kicks(), 1u);
  const walk::KickConfig kc;  // kickPeriod = base - perPower * power, at full power
  EXPECT_NEAR(k.kickPeriod(), kc.periodBase - kc.periodPerPower, 1e-6);
  EXPECT_GT(ticks, 200);  // rock, lift, draw, kick, replace, lower, rock back: about 3.4 s
  EXPECT_LT(ticks, 400);
  EXPECT_LT(swingMin, -0.9);  // leg forward of the stand's -30 degrees
  EXPECT_GT(swingMax, -0.45);  // drawn back
  const auto stand = poses::stand();
  for (std::size_t i = body::Joints::LHipYawPitch; i <= body::Joints::RAnkleRoll; ++i)
    EXPECT_NEAR(j.angles[i], stand[i], 0.02) << body::Joints::names[i] << ": back in the stand";
}

TEST(Kick, TurnAndLeftChooseTheKick) {
  using K = walk::KickGenerator::Kind;
  const std::pair<float, int> cases[] = {{0.0f, 60}, {0.0f, -60}, {1.57f, 130}, {-1.57f, -130}};
  const K want[] = {K::ForwardLeft, K::ForwardRight, K::SideLeft, K::SideRight};
  for (int i = 0; i < 4; ++i) {
    walk::KickGenerator k;
    ActionCommand::All a = ask(Body::KICK);
    a.body.turn = cases[i].first;
    a.body.left = cases[i].second;
    a.body.power = 0.5f;
    Odometry o;
    k.makeJoints(a, standing, o);
    EXPECT_EQ(k.kind(), want[i]) << i;
    EXPECT_NEAR(k.kickPeriod(), walk::KickConfig{}.periodBase - walk::KickConfig{}.periodPerPower * 0.5f, 1e-6);
  }
}
