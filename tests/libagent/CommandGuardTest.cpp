// CommandGuard: NaN dropped, range clamped, velocity clamped, stiffness clamped; all counted.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "core/CommandGuard.hpp"

using namespace libagent;
using body::Joints::limits;

namespace {
struct Fixture {
  JointArray prevA{}, prevS{}, measured{}, inA{}, inS{}, outA{}, outS{};
  AgentCounters counters;
  CommandGuard guard{0.01f};
  Fixture() {
    for (std::size_t j = 0; j < body::Joints::NUM; ++j) {
      const float mid = 0.5f * (limits[j].min + limits[j].max);
      prevA[j] = measured[j] = inA[j] = mid;
    }
    prevS.fill(0.7f);
    inS.fill(0.7f);
  }
  void run() { guard.apply(GuardInput{inA, inS}, prevA, prevS, measured, outA, outS, counters); }
};
}  // namespace

TEST(CommandGuard, PassesAValidCommandUnchanged) {
  Fixture f;
  for (std::size_t j = 0; j < body::Joints::NUM; ++j) f.inA[j] += 0.5f * f.guard.maxStep(j);
  f.run();
  EXPECT_EQ(f.outA, f.inA);
  EXPECT_EQ(f.outS, f.inS);
  EXPECT_EQ(f.counters.nanDropped + f.counters.rangeClamped + f.counters.velocityClamped, 0u);
}

TEST(CommandGuard, NaNHoldsThePreviousCommand) {
  Fixture f;
  f.inA[body::Joints::LKneePitch] = std::numeric_limits<float>::quiet_NaN();
  f.inS[body::Joints::HeadYaw] = std::numeric_limits<float>::quiet_NaN();
  f.run();
  EXPECT_EQ(f.outA[body::Joints::LKneePitch], f.prevA[body::Joints::LKneePitch]);
  EXPECT_EQ(f.outS[body::Joints::HeadYaw], f.prevS[body::Joints::HeadYaw]);
  EXPECT_EQ(f.counters.nanDropped, 2u);
}

TEST(CommandGuard, OutOfRangeIsClampedAndThenVelocityLimited) {
  Fixture f;
  const auto j = body::Joints::LKneePitch;
  f.prevA[j] = f.measured[j] = limits[j].max - 0.001f;
  f.inA[j] = limits[j].max + 1.0f;
  f.run();
  EXPECT_FLOAT_EQ(f.outA[j], limits[j].max);
  EXPECT_EQ(f.counters.rangeClamped, 1u);
  EXPECT_EQ(f.counters.velocityClamped, 0u);

  Fixture g;
  g.inA[j] = std::numeric_limits<float>::infinity();
  g.run();
  EXPECT_EQ(g.counters.rangeClamped, 1u);
  EXPECT_EQ(g.counters.velocityClamped, 1u);  // mid-range to the limit in one cycle is too fast
  EXPECT_NEAR(g.outA[j], g.prevA[j] + g.guard.maxStep(j), 1e-6);
}

TEST(CommandGuard, TooFastIsClampedToTheJointsLimitPerCycle) {
  Fixture f;
  for (std::size_t j = 0; j < body::Joints::NUM; ++j) f.inA[j] = f.prevA[j] - 0.3f;
  f.run();
  EXPECT_EQ(f.counters.velocityClamped, body::Joints::NUM);
  for (std::size_t j = 0; j < body::Joints::NUM; ++j) {
    EXPECT_NEAR(f.outA[j], f.prevA[j] - limits[j].maxVelocity * 0.01f, 1e-6) << j;
    EXPECT_GE(f.outA[j], limits[j].min);
  }
}

TEST(CommandGuard, StiffnessAboveOneIsClampedAndNegativeMeansUnchanged) {
  Fixture f;
  f.inS[0] = 3.0f;
  f.inS[1] = -1.0f;
  f.prevS[1] = 0.4f;
  f.run();
  EXPECT_EQ(f.outS[0], 1.0f);
  EXPECT_EQ(f.outS[1], 0.4f);
  EXPECT_EQ(f.counters.stiffnessClamped, 1u);
}

TEST(CommandGuard, AJointThatWasLimpStartsFromWhereItIs) {
  Fixture f;
  const auto j = body::Joints::RShoulderPitch;
  f.prevS[j] = 0.0f;
  f.prevA[j] = 0.0f;     // meaningless while limp
  f.measured[j] = 1.2f;  // where the arm actually hangs
  f.inA[j] = 1.2f + 0.5f * f.guard.maxStep(j);
  f.run();
  EXPECT_FLOAT_EQ(f.outA[j], f.inA[j]);
  EXPECT_EQ(f.counters.velocityClamped, 0u);
}

TEST(CommandGuard, ALimpJointFollowsTheMeasuredAngle) {
  Fixture f;
  const auto j = body::Joints::HeadPitch;
  f.inS[j] = 0.0f;
  f.inA[j] = std::numeric_limits<float>::quiet_NaN();
  f.measured[j] = 0.2f;
  f.run();
  EXPECT_FLOAT_EQ(f.outA[j], 0.2f);
  EXPECT_EQ(f.outS[j], 0.0f);
}
