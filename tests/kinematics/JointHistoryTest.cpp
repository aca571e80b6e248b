// Issue 13: a camera frame's kinematics come from the joint angles at the frame's time
// (types/JointHistory.hpp), not from Motion's newest sensor frame.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "perception/PerceptionStages.hpp"
#include "types/JointHistory.hpp"

namespace {

using Angles = std::array<float, body::Joints::NUM>;

// How far apart two camera orientations are: the largest difference of their rotations' entries.
float rotationDiff(const kinematics::RigidTransform& a, const kinematics::RigidTransform& b) {
  float d = 0;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) d = std::max(d, std::abs(a.R[i][j] - b.R[i][j]));
  return d;
}

Angles yaw(float rad) {
  Angles a{};
  a[body::Joints::HeadYaw] = rad;
  return a;
}

TEST(JointHistory, EmptyLeavesTheAnglesAlone) {
  JointHistory h;
  Angles out = yaw(0.5f);
  EXPECT_EQ(h.at(1000, out), 0);
  EXPECT_FLOAT_EQ(out[body::Joints::HeadYaw], 0.5f);
}

TEST(JointHistory, InterpolatesBetweenTheSamplesAroundTheTime) {
  JointHistory h;
  for (int i = 0; i < 5; ++i) h.push(10'000 * i, yaw(0.1f * static_cast<float>(i)));
  Angles out{};
  EXPECT_EQ(h.at(25'000, out), 25'000);
  EXPECT_NEAR(out[body::Joints::HeadYaw], 0.25f, 1e-6);
  EXPECT_EQ(h.at(30'000, out), 30'000);
  EXPECT_NEAR(out[body::Joints::HeadYaw], 0.3f, 1e-6);
}

TEST(JointHistory, HoldsTheEndsBeyondTheHistory) {
  JointHistory h;
  for (int i = 0; i < 5; ++i) h.push(10'000 * i, yaw(0.1f * static_cast<float>(i)));
  Angles out{};
  EXPECT_EQ(h.at(99'000, out), 40'000);  // newer than the newest sensor frame: the newest
  EXPECT_NEAR(out[body::Joints::HeadYaw], 0.4f, 1e-6);
  EXPECT_EQ(h.at(-5'000, out), 0);  // older than all held: the oldest (stamp 0 here)
  EXPECT_NEAR(out[body::Joints::HeadYaw], 0.0f, 1e-6);
}

TEST(JointHistory, KeepsOnlyTheLastSamplesOnceItWraps) {
  JointHistory h;
  const int n = static_cast<int>(JointHistory::kSize) * 3 + 5;
  for (int i = 0; i < n; ++i) h.push(10'000 * i, yaw(0.01f * static_cast<float>(i)));
  ASSERT_EQ(h.size(), JointHistory::kSize);
  EXPECT_EQ(h.newest().timestampUs, 10'000 * (n - 1));
  EXPECT_EQ(h.newest(JointHistory::kSize - 1).timestampUs, 10'000 * (n - static_cast<int>(JointHistory::kSize)));
  Angles out{};
  h.at(10'000 * (n - 3) + 5'000, out);
  EXPECT_NEAR(out[body::Joints::HeadYaw], 0.01f * (n - 3) + 0.005f, 1e-5);
  h.at(0, out);  // long gone: the oldest held
  EXPECT_NEAR(out[body::Joints::HeadYaw], 0.01f * (n - static_cast<int>(JointHistory::kSize)), 1e-5);
}

// The Kinematics stage: a head turning at 1.7 rad/s (the scan's speed), a frame stamped 40 ms
// before Motion's newest sensor frame. The camera must point where it pointed at the frame's
// stamp plus the joint delay, not where the head is now.
TEST(KinematicsStage, UsesTheJointsOfTheFramesTimePlusTheDelay) {
  kinematics::KinematicsConfig config;
  config.jointDelayMs = 10;
  stage::Kinematics stage(config);
  PerceptionCycle c;
  const float speed = 1.7f;  // rad/s
  for (int i = 0; i <= 10; ++i) {
    const std::int64_t t = 1'000'000 + 10'000 * i;
    c.motion.jointHistory.push(t, yaw(speed * static_cast<float>(t - 1'000'000) / 1e6f));
  }
  c.motion.sensors.jointAngles = c.motion.jointHistory.newest().angles;  // yaw 0.17 at 1.10 s
  c.frame.timestampUs = 1'060'000;                                      // joints of 1.07 s: 0.119

  stage.run(c);
  const kinematics::RobotGeometry framesTime = c.perception.geometry;

  kinematics::Kinematics reference(config);
  kinematics::RobotGeometry expected, newest;
  reference.update(yaw(speed * 0.070f), kinematics::supportFootFromFsrs(c.motion.sensors), expected);
  reference.update(c.motion.sensors.jointAngles, kinematics::supportFootFromFsrs(c.motion.sensors), newest);
  const auto& got = framesTime.cameraOf(kinematics::Camera::Top).cameraToRobot;
  const auto& want = expected.cameraOf(kinematics::Camera::Top).cameraToRobot;
  const auto& now = newest.cameraOf(kinematics::Camera::Top).cameraToRobot;
  EXPECT_LT(rotationDiff(got, want), 1e-4);
  EXPECT_GT(rotationDiff(got, now), 0.04);  // the newest angles are 3 degrees off

  c.frame.timestampUs = 0;  // no frame (no camera): the newest angles
  stage.run(c);
  EXPECT_LT(rotationDiff(c.perception.geometry.cameraOf(kinematics::Camera::Top).cameraToRobot, now), 1e-4);
}

}  // namespace
