// Issue 13: kinematics.torso=imu takes the torso's roll and pitch over the ground from the
// inertial unit (InertialAngleX/Y) instead of the legs' flat support foot. A known IMU tilt must
// give the known camera pose: the standing robot as a rigid body tipped about its support sole.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "perception/PerceptionStages.hpp"
#include "perception/kinematics/ForwardKinematics.hpp"
#include "perception/kinematics/Kinematics.hpp"
#include "perception/kinematics/TorsoTiltFilter.hpp"

namespace {

using kinematics::Camera;
using kinematics::RigidTransform;
using kinematics::RobotGeometry;
using kinematics::SupportFoot;
using kinematics::TorsoTilt;
using Angles = std::array<float, body::Joints::NUM>;

using kinematics::toEigen;

double pitchOf(const RigidTransform& cam) { return -std::asin(cam.R[2][0]); }  // below horizontal

RobotGeometry geometry(const Angles& j, TorsoTilt tilt, std::array<float, 2> imu,
                       SupportFoot support = SupportFoot::Left) {
  kinematics::KinematicsConfig config;
  config.torsoTilt = tilt;
  RobotGeometry g;
  kinematics::Kinematics(config).update(j, support, g, &imu);
  return g;
}

// The flat robot tipped by Ry(pitch) Rx(roll) about the support sole's origin (on the ground).
Eigen::Isometry3d tipped(const RobotGeometry& flat, const Eigen::Isometry3d& cameraToRobot, SupportFoot s,
                         double roll, double pitch) {
  const Eigen::Vector3d pivot = toEigen(flat.sole[s == SupportFoot::Left ? 0 : 1]).translation();
  Eigen::Isometry3d about = Eigen::Isometry3d::Identity();
  about.linear() = kinematics::rotY(pitch) * kinematics::rotX(roll);
  about.translation() = pivot - about.linear() * pivot;
  return about * cameraToRobot;
}

void expectNear(const Eigen::Isometry3d& got, const Eigen::Isometry3d& want, double mm, double rot) {
  EXPECT_LT((got.translation() - want.translation()).norm(), mm)
      << "got " << got.translation().transpose() << " want " << want.translation().transpose();
  EXPECT_LT((got.linear() - want.linear()).cwiseAbs().maxCoeff(), rot);
}

TEST(TorsoTilt, LevelImuOnStraightLegsIsTheLegsPose) {
  const Angles j{};
  const RobotGeometry legs = geometry(j, TorsoTilt::Legs, {0, 0});
  const RobotGeometry imu = geometry(j, TorsoTilt::Imu, {0, 0});
  for (Camera c : {Camera::Top, Camera::Bottom})
    expectNear(toEigen(imu.cameraOf(c).cameraToRobot), toEigen(legs.cameraOf(c).cameraToRobot), 0.01, 1e-5);
}

// 2 degrees forward and 1.5 degrees of roll (+ lifts the left side), straight legs, head turned: each camera is where the standing
// robot tipped by exactly that about its support sole puts it, and the top camera's pitch below
// the horizontal grows by the 2 degrees (head yaw 0).
TEST(TorsoTilt, KnownImuTiltGivesTheTippedRobotsCameras) {
  const double roll = 1.5 * M_PI / 180, pitch = 2.0 * M_PI / 180;
  for (SupportFoot s : {SupportFoot::Left, SupportFoot::Right}) {
    Angles j{};
    j[body::Joints::HeadYaw] = 0.6f;
    j[body::Joints::HeadPitch] = 0.2f;
    const RobotGeometry flat = geometry(j, TorsoTilt::Legs, {0, 0}, s);
    const RobotGeometry imu = geometry(j, TorsoTilt::Imu, {static_cast<float>(roll), static_cast<float>(pitch)}, s);
    for (Camera c : {Camera::Top, Camera::Bottom}) {
      const Eigen::Isometry3d want = tipped(flat, toEigen(flat.cameraOf(c).cameraToRobot), s, roll, pitch);
      expectNear(toEigen(imu.cameraOf(c).cameraToRobot), want, 0.05, 1e-5);
    }
    // The support sole stays where it was on the ground.
    const int si = s == SupportFoot::Left ? 0 : 1;
    EXPECT_NEAR(imu.sole[si].t.x, flat.sole[si].t.x, 1e-3);
    EXPECT_NEAR(imu.sole[si].t.y, flat.sole[si].t.y, 1e-3);
    EXPECT_NEAR(imu.sole[si].t.z, 0.0, 1e-3);
  }
  Angles j{};
  const RobotGeometry flat = geometry(j, TorsoTilt::Legs, {0, 0});
  const RobotGeometry fwd = geometry(j, TorsoTilt::Imu, {0, static_cast<float>(pitch)});
  EXPECT_NEAR(pitchOf(fwd.cameraOf(Camera::Top).cameraToRobot),
              pitchOf(flat.cameraOf(Camera::Top).cameraToRobot) + pitch, 1e-5);
  // Leaning forward lowers the camera and moves it forward.
  EXPECT_LT(fwd.cameraOf(Camera::Top).cameraToRobot.t.z, flat.cameraOf(Camera::Top).cameraToRobot.t.z);
  EXPECT_GT(fwd.cameraOf(Camera::Top).cameraToRobot.t.x, flat.cameraOf(Camera::Top).cameraToRobot.t.x + 10);
}

// The legs still give the yaw: a robot turned on its support leg (hip yaw-pitch) keeps the
// legs' camera yaw under the IMU's tilt, and the legs' tilt is replaced, not added to: a
// leaning leg (ankle pitch) with an IMU that says "level" gives a level torso.
TEST(TorsoTilt, ImuReplacesTheLegsTiltAndKeepsTheirYaw) {
  Angles j{};
  j[body::Joints::LHipYawPitch] = -0.3f;
  j[body::Joints::LAnklePitch] = -0.1f;
  j[body::Joints::RAnklePitch] = -0.1f;
  const RobotGeometry legs = geometry(j, TorsoTilt::Legs, {0, 0});
  const RobotGeometry imu = geometry(j, TorsoTilt::Imu, {0, 0});
  const auto yawOf = [](const RigidTransform& t) { return std::atan2(t.R[1][0], t.R[0][0]); };
  EXPECT_NEAR(yawOf(imu.torsoToRobot), yawOf(legs.torsoToRobot), 1e-5);
  EXPECT_GT(std::abs(legs.torsoToRobot.R[2][0]), 0.05);  // the legs lean the torso
  EXPECT_NEAR(imu.torsoToRobot.R[2][0], 0.0, 1e-6);      // the IMU says level
  EXPECT_NEAR(imu.torsoToRobot.R[2][1], 0.0, 1e-6);
}

TEST(TorsoTilt, NonFiniteImuFallsBackToTheLegs) {
  Angles j{};
  j[body::Joints::LAnklePitch] = -0.1f;
  const RobotGeometry legs = geometry(j, TorsoTilt::Legs, {0, 0});
  const RobotGeometry imu = geometry(j, TorsoTilt::Imu, {NAN, 0.02f});
  expectNear(toEigen(imu.cameraOf(Camera::Top).cameraToRobot), toEigen(legs.cameraOf(Camera::Top).cameraToRobot),
             1e-3, 1e-6);
}

// The stage's settings in `mode`, with the joints and the IMU taken at the frame's own time (no
// joint delay), so a test's history entry at the frame's stamp is what the stage uses.
kinematics::KinematicsConfig stageConfig(TorsoTilt mode) {
  kinematics::KinematicsConfig config;
  config.jointDelayMs = 0;
  config.torsoTilt = mode;
  return config;
}

// A frame at t: Motion's history gets the joints and IMU angles of t, the stage runs on it.
void runFrame(stage::Kinematics& st, PerceptionCycle& c, std::int64_t t, const Angles& joints,
              const std::array<float, 2>& imu) {
  c.motion.jointHistory.push(t, joints, imu[0], imu[1]);
  c.frame.timestampUs = t;
  st.run(c);
}

// The stage takes the IMU's angles from the joint history at the frame's time, like the joints.
TEST(TorsoTilt, StageUsesTheImuAnglesOfTheFramesTime) {
  const kinematics::KinematicsConfig config = stageConfig(TorsoTilt::Imu);
  stage::Kinematics st(config);
  PerceptionCycle c;
  for (int i = 0; i <= 10; ++i)
    c.motion.jointHistory.push(1'000'000 + 10'000 * i, Angles{}, 0.0f, 0.002f * static_cast<float>(i));
  c.motion.sensors.sensors[body::Sensors::InertialAngleY] = 0.02f;  // the newest
  c.frame.timestampUs = 1'050'000;                                  // pitch 0.010 then
  st.run(c);
  const RobotGeometry flat = geometry(Angles{}, TorsoTilt::Legs, {0, 0});
  EXPECT_NEAR(pitchOf(c.perception.geometry.cameraOf(Camera::Top).cameraToRobot),
              pitchOf(flat.cameraOf(Camera::Top).cameraToRobot) + 0.010, 1e-5);
}

}  // namespace

namespace {

// kinematics.torso=fused: the IMU's slow drift comes out, its quick changes stay.
TEST(TorsoTiltFilter, TakesOutTheImusSlowOffsetAndKeepsItsQuickChanges) {
  kinematics::TorsoTiltFilter f(0.1);
  const std::array<float, 2> legs = {0.0f, 0.0f};
  std::array<float, 2> out{};
  // The IMU 3 degrees off for 2 s at 30 frames/s: after 10 time constants the offset is gone.
  for (int i = 0; i <= 60; ++i) out = f.update(1'000'000 + 33'333 * i, {0.05f, -0.05f}, legs);
  EXPECT_NEAR(out[0], 0.0f, 1e-4);
  EXPECT_NEAR(out[1], 0.0f, 1e-4);
  // A sudden 1 degree of sway the legs do not see: the next frame shows two thirds of it
  // (k = 33 ms / 100 ms of it goes into the offset).
  out = f.update(1'000'000 + 33'333 * 61, {0.05f + 0.0175f, -0.05f}, legs);
  EXPECT_NEAR(out[0], 0.0175f * (1 - 0.33333f), 1e-4);
  EXPECT_NEAR(out[1], 0.0f, 1e-4);
}

TEST(TorsoTiltFilter, StartsOnTheLegsAndFallsBackToThemOnBadInput) {
  kinematics::TorsoTiltFilter f(0.1);
  const std::array<float, 2> legs = {0.01f, 0.02f};
  std::array<float, 2> out = f.update(5'000'000, {0.3f, -0.2f}, legs);
  EXPECT_FLOAT_EQ(out[0], 0.01f);
  EXPECT_FLOAT_EQ(out[1], 0.02f);
  out = f.update(5'033'000, {NAN, 0.0f}, legs);
  EXPECT_FLOAT_EQ(out[0], 0.01f);
  kinematics::TorsoTiltFilter zero(0.0);  // time constant 0: the legs alone
  zero.update(0, {0.3f, 0.3f}, legs);
  out = zero.update(33'000, {0.5f, 0.1f}, legs);
  EXPECT_FLOAT_EQ(out[0], 0.01f);
  EXPECT_FLOAT_EQ(out[1], 0.02f);
}

// The stage in fused mode: a constant IMU offset goes, and the camera ends up on the legs'.
TEST(TorsoTilt, FusedStageForgetsAConstantImuOffset) {
  const kinematics::KinematicsConfig config = stageConfig(TorsoTilt::Fused);
  stage::Kinematics st(config);
  PerceptionCycle c;
  const RobotGeometry flat = geometry(Angles{}, TorsoTilt::Legs, {0, 0});
  for (int i = 0; i < 40; ++i) {
    runFrame(st, c, 1'000'000 + 33'333 * i, Angles{}, {0.04f, 0.04f});
  }
  EXPECT_NEAR(pitchOf(c.perception.geometry.cameraOf(Camera::Top).cameraToRobot),
              pitchOf(flat.cameraOf(Camera::Top).cameraToRobot), 1e-4);
}


// The stage in fused mode computes the leg chain once and the cameras once from the fused tilt
// (issue 12's review): its output must be, to the bit, one Kinematics::update with that tilt
// given as the IMU's. The reference re-derives the fused tilt on its own filter from a
// legs-only update. Frames with a swaying IMU and moving joints, both support feet.
TEST(TorsoTilt, FusedStageEqualsOneUpdateWithTheFusedTilt) {
  const kinematics::KinematicsConfig config = stageConfig(TorsoTilt::Fused);
  stage::Kinematics st(config);
  const kinematics::Kinematics reference(config);
  kinematics::TorsoTiltFilter referenceFilter(config.imuBlendS);
  PerceptionCycle c;
  double largestTiltChange = 0;
  for (int i = 0; i < 30; ++i) {
    const std::int64_t t = 1'000'000 + 33'333 * i;
    Angles j{};
    j[body::Joints::HeadYaw] = 0.03f * static_cast<float>(i);
    j[body::Joints::HeadPitch] = 0.1f;
    j[body::Joints::LAnklePitch] = -0.05f + 0.004f * static_cast<float>(i);
    j[body::Joints::RHipRoll] = 0.002f * static_cast<float>(i);
    const std::array<float, 2> imu = {0.02f * std::sin(0.5f * static_cast<float>(i)), 0.03f + 0.001f * static_cast<float>(i)};
    const bool right = (i / 5) % 2 == 1;
    c.motion.sensors.sensors[body::Sensors::LFootFsrFrontLeft] = right ? 0.0f : 1.0f;
    c.motion.sensors.sensors[body::Sensors::RFootFsrFrontLeft] = right ? 1.0f : 0.0f;
    runFrame(st, c, t, j, imu);

    const SupportFoot support = right ? SupportFoot::Right : SupportFoot::Left;
    RobotGeometry legs, want;
    reference.update(j, support, legs, nullptr, TorsoTilt::Legs);
    const std::array<float, 2> fused = referenceFilter.update(t, imu, kinematics::rollPitchOf(legs.torsoToRobot));
    reference.update(j, support, want, &fused, TorsoTilt::Imu);
    largestTiltChange = std::max(largestTiltChange, std::abs(static_cast<double>(want.torsoToRobot.R[2][0]) -
                                                             legs.torsoToRobot.R[2][0]));
    const RobotGeometry& got = c.perception.geometry;
    ASSERT_EQ(got.support, support) << "frame " << i;
    EXPECT_EQ(got.torsoToRobot.R, want.torsoToRobot.R) << "frame " << i;
    EXPECT_EQ(got.centreOfMass.z, want.centreOfMass.z) << "frame " << i;
    for (int s = 0; s < 2; ++s) {
      EXPECT_EQ(got.sole[s].R, want.sole[s].R) << "frame " << i;
      EXPECT_EQ(got.sole[s].t.x, want.sole[s].t.x) << "frame " << i;
      EXPECT_EQ(got.sole[s].t.z, want.sole[s].t.z) << "frame " << i;
    }
    for (Camera cam : {Camera::Top, Camera::Bottom}) {
      const auto& g = got.cameraOf(cam);
      const auto& w = want.cameraOf(cam);
      EXPECT_EQ(g.cameraToRobot.R, w.cameraToRobot.R) << "frame " << i;
      EXPECT_EQ(g.cameraToRobot.t.x, w.cameraToRobot.t.x) << "frame " << i;
      EXPECT_EQ(g.cameraToRobot.t.y, w.cameraToRobot.t.y) << "frame " << i;
      EXPECT_EQ(g.cameraToRobot.t.z, w.cameraToRobot.t.z) << "frame " << i;
      EXPECT_EQ(g.horizon.leftRow, w.horizon.leftRow) << "frame " << i;
      EXPECT_EQ(g.horizon.rightRow, w.horizon.rightRow) << "frame " << i;
      EXPECT_EQ(g.bodyRow, w.bodyRow) << "frame " << i;
    }
  }
  EXPECT_GT(largestTiltChange, 0.01);  // the fused tilt is not the legs' (the test would then say nothing)
}

}  // namespace
