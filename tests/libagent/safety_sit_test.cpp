// The safety sit's crouch and trajectory (§3.1.1): inside the limits, slow, ends limp.
#include <gtest/gtest.h>

#include <cmath>

#include "core/SafetySit.hpp"

using namespace libagent;
using body::Joints::limits;

TEST(SafetySit, CrouchKeepsAwayFromEveryEndStop) {
  const JointArray p = crouchPose();
  for (std::size_t j = 0; j < body::Joints::NUM; ++j) {
    EXPECT_GE(p[j], limits[j].min + 0.04f) << body::Joints::names[j];
    EXPECT_LE(p[j], limits[j].max - 0.04f) << body::Joints::names[j];
  }
}

TEST(SafetySit, CrouchIsADeepSymmetricSquatLeaningForward) {
  using namespace body::Joints;
  const JointArray p = crouchPose();
  EXPECT_GT(p[LKneePitch], 1.9f);  // deep knee bend
  EXPECT_EQ(p[LKneePitch], p[RKneePitch]);
  EXPECT_EQ(p[LHipPitch], p[RHipPitch]);
  EXPECT_EQ(p[LAnklePitch], p[RAnklePitch]);
  EXPECT_NEAR(p[LHipPitch] + p[LKneePitch] + p[LAnklePitch], -kTorsoLean, 1e-5);
  EXPECT_NEAR(p[LShoulderRoll], -p[RShoulderRoll], 1e-6);
  EXPECT_NEAR(p[LElbowRoll], -p[RElbowRoll], 1e-6);
}

TEST(SafetySit, MovesSmoothlyWithinTheVelocityFractionThenRelaxesToLimp) {
  JointArray from{};
  from[body::Joints::LShoulderPitch] = -2.0f;  // arm up: the longest way to go
  from[body::Joints::HeadYaw] = 2.0f;
  SitConfig c;
  SafetySit sit;
  sit.start(from, c);
  EXPECT_GE(sit.sitCycles(), 200);  // at least sit_min_seconds
  JointArray prev = from, a{}, s{};
  int cycles = 0;
  while (!sit.done()) {
    sit.step(a, s);
    ++cycles;
    for (std::size_t j = 0; j < body::Joints::NUM; ++j) {
      EXPECT_LE(std::fabs(a[j] - prev[j]), c.velocityFraction * limits[j].maxVelocity * c.cycleSeconds * 1.001f)
          << body::Joints::names[j] << " at cycle " << cycles;
      EXPECT_GE(s[j], 0.0f);
      EXPECT_LE(s[j], c.stiffness);
    }
    prev = a;
    ASSERT_LT(cycles, 10000);
  }
  EXPECT_EQ(cycles, sit.sitCycles() + sit.relaxCycles());
  const JointArray target = crouchPose();
  for (std::size_t j = 0; j < body::Joints::NUM; ++j) {
    EXPECT_FLOAT_EQ(a[j], target[j]);
    EXPECT_EQ(s[j], 0.0f);
  }
}

TEST(SafetySit, StiffnessRampsDownOnlyAfterThePoseIsReached) {
  SafetySit sit;
  SitConfig c;
  sit.start(crouchPose(), c);
  JointArray a{}, s{};
  for (int i = 0; i < sit.sitCycles(); ++i) {
    sit.step(a, s);
    EXPECT_EQ(s[0], c.stiffness);
  }
  EXPECT_TRUE(sit.relaxing());
  float last = c.stiffness;
  while (!sit.done()) {
    sit.step(a, s);
    EXPECT_LT(s[0], last);
    last = s[0];
  }
}
