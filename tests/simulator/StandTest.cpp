// Issue 4's physics tests: the robot stands for 10 s at full stiffness without falling, falls
// when stiffness goes to 0, and a push of a given impulse knocks it over.
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include "SimTestWorld.hpp"

namespace J = body::Joints;

TEST(Stand, StandsTenSecondsAtFullStiffness) {
  sim::SimWorld w(simtest::config(), {simtest::standingAt(-1000, 500, 0.3)});
  const double startHeight = w.torsoHeight(0);
  const auto start = w.groundTruth().objects[0];
  double minHeight = 10, maxHeight = 0;
  for (int c = 0; c < 1000; ++c) {
    w.command(0, sim::standPose(1.0f));
    w.step10ms();
    ASSERT_FALSE(w.fallen(0)) << "fell after " << c * 10 << " ms";
    minHeight = std::min(minHeight, w.torsoHeight(0));
    maxHeight = std::max(maxHeight, w.torsoHeight(0));
  }
  const auto end = w.groundTruth().objects[0];
  // Standing still: the torso holds its height (a few mm of servo sag) and the robot its place.
  EXPECT_GT(minHeight, startHeight - 0.02);
  EXPECT_LT(maxHeight, startHeight + 0.005);
  EXPECT_NEAR(end.x, start.x, 20);
  EXPECT_NEAR(end.y, start.y, 20);
  EXPECT_NEAR(end.heading, 0.3, 0.03);
  // The joints are where STAND asks, within the servo's sag under load.
  const SensorValues& s = w.sensors(0);
  EXPECT_NEAR(s.jointAngles[J::LKneePitch], units::deg2rad(60), units::deg2rad(6));
  EXPECT_NEAR(s.jointAngles[J::RHipPitch], units::deg2rad(-30), units::deg2rad(6));
  EXPECT_NEAR(s.jointAngles[J::HeadYaw], 0, units::deg2rad(1));
  EXPECT_NEAR(std::fabs(s.sensors[body::Sensors::InertialAngleY]), 0, units::deg2rad(5));
}

TEST(Stand, FallsWhenStiffnessGoesToZero) {
  sim::SimWorld w(simtest::config(), {simtest::standingAt(0, 0, 0)});
  EXPECT_EQ(simtest::hold(w, 0, sim::standPose(1.0f), 1.0), 0);
  const int fallen = simtest::hold(w, 0, sim::standPose(0.0f), 3.0);
  EXPECT_TRUE(w.fallen(0));
  EXPECT_GT(fallen, 100);  // down within two of the three seconds
  // Limp: the servos draw nothing and report stiffness 0.
  for (std::size_t j = 0; j < J::NUM; ++j) {
    EXPECT_EQ(w.sensors(0).jointStiffnesses[j], 0);
    EXPECT_EQ(w.sensors(0).jointCurrents[j], 0);
  }
}

TEST(Stand, NegativeStiffnessLeavesItUnchanged) {
  sim::SimWorld w(simtest::config(), {simtest::standingAt(0, 0, 0)});
  JointValues keep = sim::standPose(-1.0f);
  EXPECT_EQ(simtest::hold(w, 0, keep, 2.0), 0);  // still at the stiffness 1 it was placed with
  EXPECT_EQ(w.sensors(0).jointStiffnesses[J::LKneePitch], 1.0f);
}

TEST(Stand, APushKnocksItOverAndANudgeDoesNot) {
  for (const double impulse : {0.3, 4.0}) {  // N s, forwards
    sim::SimWorld w(simtest::config(), {simtest::standingAt(0, 0, 0)});
    simtest::hold(w, 0, sim::standPose(1.0f), 0.5);
    w.push(0, {impulse, 0, 0});
    simtest::hold(w, 0, sim::standPose(1.0f), 3.0);
    EXPECT_EQ(w.fallen(0), impulse > 1) << impulse << " N s";
    if (impulse > 1) {
      // Pushed forwards, it falls on its face: the Nao's AccX reads about +g lying face down
      // (it rises as the robot leans forward, §6.8).
      EXPECT_GT(w.sensors(0).sensors[body::Sensors::InertialAccX], 5);
    }
  }
}

TEST(Stand, OneMotorDrivesBothHipYawPitchJoints) {
  sim::SimWorld w(simtest::config(), {simtest::standingAt(0, 0, 0)});
  JointValues pose = sim::standPose(1.0f);
  pose.angles[J::LHipYawPitch] = -0.3f;
  simtest::hold(w, 0, pose, 1.5);
  const double left = w.sensors(0).jointAngles[J::LHipYawPitch];
  EXPECT_NEAR(left, -0.3, 0.05);
  const int right = mj_name2id(w.model(), mjOBJ_JOINT, "r0/RHipYawPitch");
  ASSERT_GE(right, 0);
  EXPECT_NEAR(w.data()->qpos[w.model()->jnt_qposadr[right]], left, 0.01);
}
