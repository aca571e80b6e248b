// §4.6 body exclusion: looking down at its chest and feet the robot sees itself at the bottom
// of the image; looking ahead it does not; every projected point of a body box lies in the
// excluded part of its column.
#include <gtest/gtest.h>

#include <random>

#include "perception/kinematics/BodyExclusion.hpp"
#include "perception/kinematics/Kinematics.hpp"

using namespace kinematics;
using J = body::Joints::JointCode;

namespace {

constexpr float DEG = 3.14159265f / 180;

JointAngles stand() {
  JointAngles q{};
  q[J::LHipPitch] = q[J::RHipPitch] = -30 * DEG;
  q[J::LKneePitch] = q[J::RKneePitch] = 60 * DEG;
  q[J::LAnklePitch] = q[J::RAnklePitch] = -30 * DEG;
  q[J::LShoulderPitch] = q[J::RShoulderPitch] = 90 * DEG;
  q[J::LShoulderRoll] = 10 * DEG;
  q[J::RShoulderRoll] = -10 * DEG;
  return q;
}

// One camera's geometry with the robot standing on its left foot.
CameraGeometry cameraAt(const JointAngles& q, Camera c) {
  RobotGeometry g;
  Kinematics().update(q, SupportFoot::Left, g);
  return g.cameraOf(c);
}

int excludedColumns(const CameraGeometry& c) {
  int n = 0;
  for (int u = 0; u < c.intrinsics.width; ++u) n += c.bodyRow[u] < c.intrinsics.height;
  return n;
}

}  // namespace

TEST(BodyExclusion, LookingDownTheBottomCameraSeesTheFeet) {
  JointAngles q = stand();
  q[J::HeadPitch] = 0.5f;  // fully down
  const CameraGeometry bottom = cameraAt(q, Camera::Bottom);
  EXPECT_GT(excludedColumns(bottom), 400);
  // The middle columns are body from somewhere in the lower half down.
  EXPECT_LT(bottom.bodyRow[320], 480);
  EXPECT_GT(bottom.bodyRow[320], 100);
  EXPECT_TRUE(bottom.isBody(320, 479));
  EXPECT_FALSE(bottom.isBody(320, 0));
}

TEST(BodyExclusion, LookingAheadTheTopCameraSeesNothingOfItself) {
  JointAngles q = stand();
  EXPECT_EQ(excludedColumns(cameraAt(q, Camera::Top)), 0);
  q[J::HeadPitch] = -0.6f;  // looking up
  EXPECT_EQ(excludedColumns(cameraAt(q, Camera::Bottom)), 0);
}

// Turning the head to the side, the shoulder comes into the bottom camera's view on that side
// (Fig 4.3: "the shoulder is blocking out part of the image").
TEST(BodyExclusion, LookingOverTheShoulderSeesTheShoulder) {
  JointAngles q = stand();
  q[J::HeadYaw] = 1.2f;  // to the left
  q[J::HeadPitch] = 0.3f;
  const CameraGeometry bottom = cameraAt(q, Camera::Bottom);
  EXPECT_GT(excludedColumns(bottom), 50);
  // Seen from the camera, which sits 54 mm forward of the neck axis, the left shoulder is
  // further left than the 69 degrees the head turned: the left side of the image.
  // The arm fills the left columns from the top; the right side stays clear at the top.
  EXPECT_EQ(bottom.bodyRow[20], 0);
  EXPECT_GT(bottom.bodyRow[600], 100);
  // The same pose mirrored (head right) sees the right arm on the right.
  q[J::HeadYaw] = -1.2f;
  const CameraGeometry mirrored = cameraAt(q, Camera::Bottom);
  EXPECT_EQ(mirrored.bodyRow[619], 0);
  EXPECT_GT(mirrored.bodyRow[39], 100);
}

// Every point of every box that projects into the image lies in the excluded part.
TEST(BodyExclusion, EveryProjectedBodyPointIsExcluded) {
  std::mt19937 rng(9);
  std::uniform_real_distribution<float> u01(0, 1), yaw(-1.8f, 1.8f), pitch(-0.2f, 0.51f);
  int inside = 0;
  for (int n = 0; n < 300; ++n) {
    JointAngles q = stand();
    q[J::HeadYaw] = yaw(rng);
    q[J::HeadPitch] = pitch(rng);
    RobotGeometry g;
    const Kinematics k;
    k.update(q, SupportFoot::Left, g);
    const BodyPose body = forwardKinematics(q);
    for (Camera c : {Camera::Top, Camera::Bottom}) {
      const CameraGeometry& cam = g.cameraOf(c);
      const Eigen::Isometry3d torsoInCamera = body.cameraOf(c).inverse();
      for (const BodyBox& box : BODY_BOXES) {
        for (int s = 0; s < 30; ++s) {
          const Eigen::Vector3d local(box.min[0] + u01(rng) * (box.max[0] - box.min[0]),
                                      box.min[1] + u01(rng) * (box.max[1] - box.min[1]),
                                      box.min[2] + u01(rng) * (box.max[2] - box.min[2]));
          const Eigen::Vector3d p = torsoInCamera * body.link[box.link] * local;
          if (p.x() < 10) continue;
          const float pu = cam.cx - cam.focalPx * static_cast<float>(p.y() / p.x());
          const float pv = cam.cy - cam.focalPx * static_cast<float>(p.z() / p.x());
          const int iu = static_cast<int>(std::lround(pu)), iv = static_cast<int>(std::lround(pv));
          if (iu < 0 || iu >= 640 || iv < 0 || iv >= 480) continue;
          ++inside;
          ASSERT_TRUE(cam.isBody(iu, iv + 1) || iv + 1 >= 480)
              << box.name << " point at (" << iu << ", " << iv << ") above the exclusion row "
              << cam.bodyRow[iu];
        }
      }
    }
  }
  EXPECT_GT(inside, 1000);
}
