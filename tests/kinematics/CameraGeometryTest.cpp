// The camera model and the per-frame update (§4.3-4.5, Appendix A.2): projection round trips,
// the horizon at infinity, distance and heading, planes at a height, the calibration offsets,
// the support foot and the robot-relative frame.
#include <gtest/gtest.h>

#include <cstdio>

#include <cmath>
#include <random>

#include "perception/kinematics/ForwardKinematics.hpp"
#include "perception/kinematics/Kinematics.hpp"
#include "perception/kinematics/LegIK.hpp"
#include "RecordFigure.hpp"

using namespace kinematics;
using J = body::Joints::JointCode;

namespace {

constexpr float DEG = 3.14159265f / 180;

JointAngles stand() {  // §3.1 STAND: knee 60, hip and ankle -30 degrees
  JointAngles q{};
  for (auto [h, k, a] : {std::array{J::LHipPitch, J::LKneePitch, J::LAnklePitch},
                         std::array{J::RHipPitch, J::RKneePitch, J::RAnklePitch}}) {
    q[h] = -30 * DEG;
    q[k] = 60 * DEG;
    q[a] = -30 * DEG;
  }
  q[J::LShoulderPitch] = q[J::RShoulderPitch] = 90 * DEG;
  q[J::LShoulderRoll] = 10 * DEG;
  q[J::RShoulderRoll] = -10 * DEG;
  q[J::LElbowRoll] = -30 * DEG;
  q[J::RElbowRoll] = 30 * DEG;
  return q;
}

JointAngles randomStandingPose(std::mt19937& rng) {
  std::uniform_real_distribution<float> u(-1, 1);
  JointAngles q = stand();
  q[J::HeadYaw] = 1.8f * u(rng);
  q[J::HeadPitch] = 0.05f + 0.45f * u(rng);
  for (J j : {J::LHipPitch, J::RHipPitch, J::LAnklePitch, J::RAnklePitch, J::LHipRoll, J::RHipRoll,
              J::LAnkleRoll, J::RAnkleRoll, J::LHipYawPitch})
    q[j] += 0.15f * u(rng);
  return q;
}

RobotGeometry geometryFor(const JointAngles& q, SupportFoot s = SupportFoot::Left,
                          const KinematicsConfig& c = {}) {
  RobotGeometry g;
  Kinematics(c).update(q, s, g);
  return g;
}

}  // namespace

TEST(CameraGeometry, PixelToGroundToPixelWithinAHundredthOfAPixel) {
  std::mt19937 rng(1);
  std::uniform_real_distribution<float> uu(0, 639), vv(0, 479);
  double worst = 0;
  int tested = 0;
  for (int n = 0; n < 200; ++n) {
    const RobotGeometry g = geometryFor(randomStandingPose(rng), n % 2 ? SupportFoot::Left : SupportFoot::Right);
    for (const CameraGeometry& cam : g.camera) {
      for (int k = 0; k < 50; ++k) {
        const float u = uu(rng), v = vv(rng);
        const auto ground = cam.pixelToPlane(u, v);
        if (!ground) {
          EXPECT_TRUE(cam.aboveHorizon(u, v) || std::abs(cam.horizon.side(u, v)) < 1e-3f);
          continue;
        }
        EXPECT_FALSE(cam.aboveHorizon(u, v));
        // Far points lose float precision in the ground coordinates; stop at 20 m.
        if (std::hypot(ground->x, ground->y) > 20000) continue;
        const auto back = cam.robotToPixel(*ground);
        ASSERT_TRUE(back);
        worst = std::max(worst, static_cast<double>(std::hypot(back->u - u, back->v - v)));
        ++tested;
      }
    }
  }
  EXPECT_GT(tested, 5000);
  EXPECT_LT(worst, 0.01);
  kintest::recordFigure("worst_px", worst);
}

TEST(CameraGeometry, HorizonIsTheImageOfTheGroundAtInfinity) {
  std::mt19937 rng(2);
  for (int n = 0; n < 200; ++n) {
    JointAngles q = randomStandingPose(rng);
    // Also lean the robot over on one leg (Fig 4.1): the horizon tilts.
    q[J::LHipRoll] += 0.3f;
    q[J::LAnkleRoll] -= 0.1f;
    const RobotGeometry g = geometryFor(q);
    for (const CameraGeometry& cam : g.camera) {
      ASSERT_TRUE(cam.horizon.exists);
      // Points on the ground ever further away converge on the horizon line.
      for (float heading : {-0.3f, 0.0f, 0.3f}) {
        // 100 km: the camera's 0.5 m height is then 5e-6 rad below the horizon, 0.004 px.
        const Point3 far{cam.cameraToRobot.t.x + 1e8f * std::cos(heading),
                         cam.cameraToRobot.t.y + 1e8f * std::sin(heading), 0};
        const auto p = cam.robotToPixel(far);
        if (!p || !cam.inImage(*p)) continue;  // not in this camera's view
        EXPECT_NEAR(cam.horizon.side(p->u, p->v) / std::hypot(cam.horizon.a, cam.horizon.b), 0, 0.02);
      }
      // Every pixel on the horizon line looks at infinity: its ray is level and meets no plane.
      for (float u = 0; u < 640; u += 64) {
        const float v = cam.horizon.rowAt(u);
        // Far outside the image a pixel subtends too small an angle for the checks below.
        if (v < -1000 || v > 1500) continue;
        const Point3 ray = cam.pixelToRay(u, v);
        const float len = std::sqrt(ray.x * ray.x + ray.y * ray.y + ray.z * ray.z);
        EXPECT_LT(std::abs(ray.z) / len, 1e-5f);
        EXPECT_FALSE(cam.pixelToPlane(u, v).has_value());
        // Just below it the ground is very far, and nearer as we go down.
        const auto d1 = cam.pixelToRR(u, v + 1), d2 = cam.pixelToRR(u, v + 10);
        if (cam.horizon.b < 0) {  // an upright camera: "below" is +v
          ASSERT_TRUE(d1 && d2);
          EXPECT_GT(d1->distance, 5000);
          EXPECT_GT(d1->distance, d2->distance);
        }
      }
      EXPECT_NEAR(cam.horizon.leftRow, cam.horizon.rowAt(0), 1e-3);
      EXPECT_NEAR(cam.horizon.rightRow, cam.horizon.rowAt(639), 1e-3);
    }
  }
}

// §4.4 by hand: upright robot, head level, the bottom camera's optical axis meets the ground
// where the geometry says.
TEST(CameraGeometry, DistanceAndHeadingOfTheImageCentre) {
  const RobotGeometry g = geometryFor(JointAngles{});
  const CameraGeometry& cam = g.cameraOf(Camera::Bottom);
  const double h = 333.01 + 150.31;  // camera above the soles
  EXPECT_NEAR(cam.heightMm(), h, 1e-3);
  EXPECT_NEAR(cam.pitchRad(), 0.6981, 1e-6);
  const auto rr = cam.pixelToRR(cam.cx, cam.cy);
  ASSERT_TRUE(rr);
  EXPECT_NEAR(rr->distance, 48.8 + h / std::tan(0.6981), 0.05);
  EXPECT_NEAR(rr->heading, 0, 1e-6);
  // A pixel to the left of the centre is to the left of the robot.
  const auto left = cam.pixelToRR(100, cam.cy);
  ASSERT_TRUE(left);
  EXPECT_GT(left->heading, 0.1);
  // Head turned: the centre's heading follows the head yaw.
  JointAngles q{};
  q[J::HeadYaw] = 0.5f;
  const auto turned = geometryFor(q).cameraOf(Camera::Bottom).pixelToRR(319.5f, 239.5f);
  ASSERT_TRUE(turned);
  EXPECT_NEAR(turned->heading, 0.5, 0.02);  // the camera sits 54 mm off the neck axis
}

// A ball centre at its radius, a post top at 800 mm: the same pixel gives a nearer point on a
// higher plane, and the ray goes through both.
TEST(CameraGeometry, PointsAtAHeight) {
  const RobotGeometry g = geometryFor(stand());
  const CameraGeometry& cam = g.cameraOf(Camera::Top);
  const float u = 400, v = 300;
  const auto ground = cam.pixelToPlane(u, v, 0), ball = cam.pixelToPlane(u, v, 28);
  ASSERT_TRUE(ground && ball);
  EXPECT_FLOAT_EQ(ball->z, 28);
  EXPECT_LT(std::hypot(ball->x, ball->y), std::hypot(ground->x, ground->y));
  const auto pb = cam.robotToPixel(*ball);
  ASSERT_TRUE(pb);
  EXPECT_NEAR(pb->u, u, 0.01);
  EXPECT_NEAR(pb->v, v, 0.01);
  // A point above the camera is hit by a ray above the horizon, not by one below it.
  EXPECT_FALSE(cam.pixelToPlane(u, v, 1000).has_value());
  const float above = cam.horizon.rowAt(u) - 50;
  const auto post = cam.pixelToPlane(u, above, 800);
  ASSERT_TRUE(post);
  EXPECT_FALSE(cam.pixelToPlane(u, above, 0).has_value());
}

TEST(CameraGeometry, FieldPointToPixel) {
  const RobotGeometry g = geometryFor(stand());
  const CameraGeometry& cam = g.cameraOf(Camera::Top);
  const AbsCoord robot{-1000, 500, 0.3f, {}};
  // A field point straight ahead of the robot, 2 m away.
  const Point3 f{robot.x + 2000 * std::cos(robot.theta), robot.y + 2000 * std::sin(robot.theta), 0};
  const Point3 rr = fieldToRobot(robot, f);
  EXPECT_NEAR(rr.x, 2000, 1e-2);
  EXPECT_NEAR(rr.y, 0, 1e-2);
  const Point3 back = robotToField(robot, rr);
  EXPECT_NEAR(back.x, f.x, 1e-2);
  EXPECT_NEAR(back.y, f.y, 1e-2);
  const auto p = cam.robotToPixel(rr);
  ASSERT_TRUE(p);
  EXPECT_TRUE(cam.inImage(*p));
  EXPECT_NEAR(p->u, cam.cx, 2.0);  // straight ahead: the image's middle column
  // Behind the robot: not visible.
  EXPECT_FALSE(cam.robotToPixel({-2000, 0, 0}).has_value());
}

// §4.7: pitch offset Y moves the horizon down by f tan(offset) at the image centre; yaw
// offset X moves the heading of the centre pixel.
TEST(CameraGeometry, CalibrationOffsetsMoveTheView) {
  const JointAngles q = stand();
  const RobotGeometry a = geometryFor(q);
  KinematicsConfig c;
  c.cameraOffsetYTop = 2;
  c.cameraOffsetXBottom = 3;
  const RobotGeometry b = geometryFor(q, SupportFoot::Left, c);
  const auto& ta = a.cameraOf(Camera::Top);
  const auto& tb = b.cameraOf(Camera::Top);
  EXPECT_NEAR(tb.pitchRad() - ta.pitchRad(), 2 * DEG, 1e-5);
  // Looking further down puts the horizon higher in the image, by f tan(2 deg) at the centre.
  EXPECT_NEAR(ta.horizon.rowAt(ta.cx) - tb.horizon.rowAt(tb.cx), ta.focalPx * std::tan(2 * DEG), 3);
  EXPECT_NEAR(tb.cameraToRobot.t.z, ta.cameraToRobot.t.z, 1e-3);
  // The yaw offset turns the optical axis about the vertical: the centre pixel's ground point,
  // seen from the camera, turns by the offset.
  auto bearing = [](const CameraGeometry& cam) {
    const auto p = cam.pixelToPlane(cam.cx, cam.cy);
    return std::atan2(p->y - cam.cameraToRobot.t.y, p->x - cam.cameraToRobot.t.x);
  };
  EXPECT_NEAR(bearing(b.cameraOf(Camera::Bottom)) - bearing(a.cameraOf(Camera::Bottom)), 3 * DEG, 0.05 * DEG);
  // The bottom camera's pitch is not touched by a top-camera offset.
  EXPECT_NEAR(b.cameraOf(Camera::Bottom).pitchRad(), a.cameraOf(Camera::Bottom).pitchRad(), 1e-6);

  // bodyPitchOffset leans the torso forward: both cameras look further down, lower.
  KinematicsConfig lean;
  lean.bodyPitchOffset = 2.5f;
  const RobotGeometry l = geometryFor(q, SupportFoot::Left, lean);
  for (Camera cam : {Camera::Top, Camera::Bottom}) {
    EXPECT_NEAR(l.cameraOf(cam).pitchRad() - a.cameraOf(cam).pitchRad(), 2.5f * DEG, 1e-5);
    EXPECT_LT(l.cameraOf(cam).heightMm(), a.cameraOf(cam).heightMm());
  }
}

TEST(Kinematics, SupportFootFromTheFootSensors) {
  SensorValues s{};
  using S = body::Sensors::SensorCode;
  s.sensors[S::LFootFsrFrontLeft] = 0.5f;
  s.sensors[S::RFootFsrRearRight] = 0.2f;
  s.sensors[S::RFootFsrFrontLeft] = 0.2f;
  EXPECT_EQ(supportFootFromFsrs(s), SupportFoot::Left);
  s.sensors[S::RFootFsrRearLeft] = 0.2f;
  EXPECT_EQ(supportFootFromFsrs(s), SupportFoot::Right);
  SensorValues none{};
  EXPECT_EQ(supportFootFromFsrs(none), SupportFoot::Left);
}

// Appendix A.2: origin on the ground midway between the feet, x midway between their
// directions; with both feet down either support foot gives the same frame.
TEST(Kinematics, RobotRelativeFrameIsMidwayBetweenTheFeet) {
  // Both feet flat on the ground, 8 degrees toes out each (the leg IK makes the pose).
  JointAngles q = stand();
  Eigen::Isometry3d left = Eigen::Isometry3d::Identity(), right = Eigen::Isometry3d::Identity();
  left.translation() = Eigen::Vector3d(5, 60, -300);
  right.translation() = Eigen::Vector3d(5, -60, -300);
  left.linear() = rotZ(0.14);
  right.linear() = rotZ(-0.14);
  const LegsIKResult ik = solveLegs(left, right);
  ASSERT_TRUE(ik.ok());
  setLegAngles(Side::Left, ik.leg[0].best(), q);
  setLegAngles(Side::Right, ik.leg[1].best(), q);
  const RobotGeometry l = geometryFor(q, SupportFoot::Left), r = geometryFor(q, SupportFoot::Right);
  for (const RobotGeometry* g : {&l, &r}) {
    const auto& sl = g->sole[0].t;
    const auto& sr = g->sole[1].t;
    EXPECT_NEAR(sl.x + sr.x, 0, 1e-3);
    EXPECT_NEAR(sl.y + sr.y, 0, 1e-3);
    EXPECT_NEAR(sl.z, 0, 1e-3);
    EXPECT_NEAR(sr.z, 0, 1e-3);
    EXPECT_GT(sl.y, 40);
    // Feet directions: yaw of left = - yaw of right.
    const float yl = std::atan2(g->sole[0].R[1][0], g->sole[0].R[0][0]);
    const float yr = std::atan2(g->sole[1].R[1][0], g->sole[1].R[0][0]);
    EXPECT_NEAR(yl + yr, 0, 1e-4);
    EXPECT_NEAR(yl, 0.14 + ik.leg[0].yawErrorRad, 1e-4);  // toes out
    EXPECT_GT(yl, 0.1);
  }
  for (int c = 0; c < 2; ++c)
    EXPECT_NEAR(l.camera[c].cameraToRobot.t.z, r.camera[c].cameraToRobot.t.z, 1e-3);
  // Standing, the centre of mass is above the feet.
  EXPECT_NEAR(l.centreOfMass.y, 0, 1);
  EXPECT_GT(l.centreOfMass.z, 200);
  EXPECT_LT(std::abs(l.centreOfMass.x), 40);

  // One leg lifted: the robot frame stays on the ground under the support foot's plane,
  // midway in x-y between the support sole and the lifted sole's ground projection.
  JointAngles lift = stand();
  lift[J::RHipPitch] -= 0.4f;
  lift[J::RKneePitch] += 0.8f;
  lift[J::RAnklePitch] -= 0.4f;
  const RobotGeometry g = geometryFor(lift, SupportFoot::Left);
  EXPECT_NEAR(g.sole[0].t.z, 0, 1e-3);
  EXPECT_GT(g.sole[1].t.z, 20);
  EXPECT_NEAR(g.sole[0].t.y + g.sole[1].t.y, 0, 1e-3);
}

TEST(Kinematics, RejectsIntrinsicsItCannotHold) {
  CameraIntrinsics wide;
  wide.width = 4000;
  EXPECT_THROW(Kinematics({}, wide, {}), std::invalid_argument);
  CameraIntrinsics fov;
  fov.horizontalFovRad = 0;
  EXPECT_THROW(Kinematics({}, {}, fov), std::invalid_argument);
  try {
    Kinematics({}, wide, {});
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("top camera"), std::string::npos);
  }
}
