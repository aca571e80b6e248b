// The safety sit's crouch and trajectory (§3.1.1): inside the limits, slow, ends limp (or, opt-in, holding).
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

// Opt-in end state (SafetySit.hpp: the simulator's limp robot folds out of any crouch): the
// crouch leans only kHoldTorsoLean, the joints with no end stop to rest on keep holdStiffness,
// the rest end limp (knees and ankles then rest on their stops).
TEST(SafetySit, HoldingEndsWithOnlyTheJointsWithoutAStopToRestOnStiff) {
  using namespace body::Joints;
  SitConfig c;
  c.holdStiffness = 0.3f;
  SafetySit sit;
  sit.start(crouchPose(), c);
  JointArray a{}, s{};
  while (!sit.done()) {
    sit.step(a, s);
    for (std::size_t j = 0; j < NUM; ++j) {
      EXPECT_GE(s[j], heldAfterSit(j) ? c.holdStiffness : 0.0f) << names[j];
      EXPECT_LE(s[j], c.stiffness) << names[j];
    }
  }
  const JointArray crouch = crouchPose(kHoldTorsoLean);
  EXPECT_NEAR(crouch[LHipPitch] + crouch[LKneePitch] + crouch[LAnklePitch], -kHoldTorsoLean, 1e-5);
  int held = 0;
  for (std::size_t j = 0; j < NUM; ++j) {
    EXPECT_FLOAT_EQ(a[j], crouch[j]) << names[j];
    EXPECT_FLOAT_EQ(s[j], heldAfterSit(j) ? c.holdStiffness : 0.0f) << names[j];
    held += heldAfterSit(j);
  }
  EXPECT_EQ(held, 7);  // hip pitches, LHipYawPitch, hip and ankle rolls
  EXPECT_FALSE(heldAfterSit(LKneePitch));
  EXPECT_FALSE(heldAfterSit(LAnklePitch));
  JointArray ha{}, hs{};
  sit.hold(ha, hs);
  EXPECT_EQ(ha, a);
  EXPECT_EQ(hs, s);
}

TEST(SafetySit, WithoutHoldingTheEndStateIsLimp) {
  SafetySit sit;
  sit.start(crouchPose(), SitConfig{});
  JointArray a{}, s{};
  sit.hold(a, s);
  EXPECT_EQ(a, crouchPose());
  for (float x : s) EXPECT_EQ(x, 0.0f);
}
