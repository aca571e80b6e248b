// Issue 4's camera test: a frame of a known scene shows the ball and a goal post where
// pinhole geometry, computed here from the camera pose MuJoCo reports, says they should be,
// within 2 px. Colours are told apart by hue in the frame's own YUV.
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <cmath>
#include <cstdio>
#include <optional>

#include "FieldXml.hpp"
#include "SimTestWorld.hpp"
#include "perception/kinematics/CameraIntrinsics.hpp"

namespace J = body::Joints;

namespace {

struct Pixel {
  double u, v;  // continuous image coordinates: pixel (i, j) spans [i, i+1) x [j, j+1), v down
  bool inFront;
};

// Independent pinhole projection: MuJoCo's camera looks along -z of its frame, +y up, +x right.
Pixel project(const sim::CameraPose& c, const sim::Vec3& world) {
  const sim::Vec3 d = sim::sub(world, c.position);
  const sim::Mat3& R = c.rotation;  // columns: camera axes in the world
  const double x = R[0] * d[0] + R[3] * d[1] + R[6] * d[2];
  const double y = R[1] * d[0] + R[4] * d[1] + R[7] * d[2];
  const double z = R[2] * d[0] + R[5] * d[1] + R[8] * d[2];
  return {c.width / 2.0 + c.focalPx * x / -z, c.height / 2.0 - c.focalPx * y / -z, z < 0};
}

double hueDeg(int U, int V) { return std::atan2(V - 128.0, U - 128.0) * 180 / M_PI; }
double chroma(int U, int V) { return std::hypot(U - 128.0, V - 128.0); }

bool isOrange(int U, int V) {
  const double h = hueDeg(U, V);
  return chroma(U, V) > 15 && h > 115 && h < 150;
}
bool isYellow(int U, int V) {
  const double h = hueDeg(U, V);
  return chroma(U, V) > 15 && h > 152 && h < 180;
}

// Sets the robot up at the field centre facing the yellow goal, head tilted down a little so
// both the ball 1.5 m ahead and the goal posts 3 m ahead are in the top camera's view.
struct Scene {
  sim::SimWorld world;
  sim::YuvFrame frame;
  sim::CameraPose camera;
  Scene(double headYaw, double headPitch, double ballX, double ballY)
      : world(simtest::config(), {simtest::standingAt(0, 0, 0)}) {
    JointValues pose = sim::standPose(1.0f);
    pose.angles[J::HeadYaw] = static_cast<float>(headYaw);
    pose.angles[J::HeadPitch] = static_cast<float>(headPitch);
    world.placeBall(ballX, ballY);
    simtest::hold(world, 0, pose, 1.5);
    frame = world.render(0, sim::Camera::Top);
    camera = world.cameraPose(0, sim::Camera::Top);
  }
};

}  // namespace

TEST(Camera, FrameIsYuv422OfTheConfiguredSize) {
  Scene s(0, 0.3, 1500, 0);
  EXPECT_EQ(s.frame.width, 640);
  EXPECT_EQ(s.frame.height, 480);
  EXPECT_EQ(s.frame.yuyv.size(), 640u * 480 * 2);
  EXPECT_EQ(s.frame.timestampUs, s.world.timeUs());
  // The lower half of the view is carpet: mostly green (hue about -120 degrees).
  int green = 0, total = 0;
  for (int y = 400; y < 480; y += 4)
    for (int x = 0; x < 640; x += 4) {
      std::uint8_t Y, U, V;
      s.frame.pixel(x, y, Y, U, V);
      const double h = hueDeg(U, V);
      green += chroma(U, V) > 15 && h < -100 && h > -150;
      ++total;
    }
  EXPECT_GT(green, total * 8 / 10);
}

TEST(Camera, BallAndGoalPostAppearWherePinholeGeometrySays) {
  Scene s(0.0, 0.3, 1500, -180);
  const sim::ObjectTruth ball = s.world.groundTruth().at("ball");  // a copy: the frame is a temporary
  const Pixel expected = project(s.camera, {ball.x / 1000, ball.y / 1000, ball.z / 1000});
  ASSERT_TRUE(expected.inFront);

  double su = 0, sv = 0;
  int n = 0;
  for (int y = 0; y < s.frame.height; ++y)
    for (int x = 0; x < s.frame.width; ++x) {
      std::uint8_t Y, U, V;
      s.frame.pixel(x, y, Y, U, V);
      if (isOrange(U, V)) su += x + 0.5, sv += y + 0.5, ++n;
    }
  ASSERT_GT(n, 200) << "no ball in the frame";
  std::printf("ball: %d px, centroid (%.2f, %.2f), projected (%.2f, %.2f)\n", n, su / n, sv / n, expected.u,
              expected.v);
  EXPECT_NEAR(su / n, expected.u, 2.0);
  EXPECT_NEAR(sv / n, expected.v, 2.0);

  // The yellow goal's right-hand post (y < 0): along each image row, the middle of its
  // yellow run lies on the projection of the post's axis.
  const sim::GoalPost post = sim::goalPost(s.world.config().field, true, false);
  ASSERT_TRUE(post.yellow);
  const Pixel low = project(s.camera, {post.x, post.y, 0.1});
  const Pixel high = project(s.camera, {post.x, post.y, 0.6});
  ASSERT_TRUE(low.inFront && high.inFront);
  int rows = 0;
  double worst = 0;
  for (int y = 0; y < s.frame.height; ++y) {
    const double t = (y + 0.5 - low.v) / (high.v - low.v);
    if (t < 0.05 || t > 0.95) continue;  // stay clear of the base and the frame's edge
    const double axisU = low.u + t * (high.u - low.u);
    double sum = 0;
    int count = 0;
    for (int x = std::max(0, static_cast<int>(axisU) - 40); x < std::min(640, static_cast<int>(axisU) + 40); ++x) {
      std::uint8_t Y, U, V;
      s.frame.pixel(x, y, Y, U, V);
      if (isYellow(U, V)) sum += x + 0.5, ++count;
    }
    if (count < 3) continue;
    ++rows;
    worst = std::max(worst, std::fabs(sum / count - axisU));
  }
  ASSERT_GT(rows, 20) << "the post is not in the frame";
  std::printf("post: %d rows, worst column error %.2f px\n", rows, worst);
  EXPECT_LT(worst, 2.0);
}

TEST(Camera, TurningTheHeadMovesTheBallAcrossTheImage) {
  // Head yawed left: the ball straight ahead moves to the right of the image centre, by the
  // angle the camera turned.
  Scene left(0.25, 0.3, 1500, 0);
  double su = 0;
  int n = 0;
  for (int y = 0; y < 480; ++y)
    for (int x = 0; x < 640; ++x) {
      std::uint8_t Y, U, V;
      left.frame.pixel(x, y, Y, U, V);
      if (isOrange(U, V)) su += x + 0.5, ++n;
    }
  ASSERT_GT(n, 100);
  const double f = left.camera.focalPx;
  EXPECT_GT(su / n, 320 + f * std::tan(0.15));
  EXPECT_LT(su / n, 320 + f * std::tan(0.35));
}

TEST(Camera, BottomCameraLooksFortyDegreesDown) {
  sim::SimWorld w(simtest::config(), {simtest::standingAt(0, 0, 0)});
  JointValues pose = sim::standPose(1.0f);
  simtest::hold(w, 0, pose, 0.5);
  const sim::CameraPose top = w.cameraPose(0, sim::Camera::Top);
  const sim::CameraPose bottom = w.cameraPose(0, sim::Camera::Bottom);
  // The viewing direction is -column 2; its angle below the top camera's is the 40 degree
  // tilt of the V3's bottom camera (the URDF's 0.6981 rad).
  const sim::Vec3 dt{-top.rotation[2], -top.rotation[5], -top.rotation[8]};
  const sim::Vec3 db{-bottom.rotation[2], -bottom.rotation[5], -bottom.rotation[8]};
  EXPECT_NEAR(std::acos(sim::dot(dt, db)) * 180 / M_PI, 40.0, 0.1);
  EXPECT_GT(top.position[2], bottom.position[2] + 0.04);
  const sim::YuvFrame f = w.render(0, sim::Camera::Bottom);
  EXPECT_EQ(f.yuyv.size(), 640u * 480 * 2);
}

TEST(Camera, RendersWithTheIntrinsicsRunswiftAssumes) {
  sim::SimWorld w(simtest::config(), {simtest::standingAt(0, 0, 0)});
  const kinematics::CameraIntrinsics k;
  for (sim::Camera c : {sim::Camera::Top, sim::Camera::Bottom}) {
    const sim::CameraPose p = w.cameraPose(0, c);
    EXPECT_EQ(p.width, k.width);
    EXPECT_EQ(p.height, k.height);
    EXPECT_NEAR(p.focalPx, k.focalPx(), 0.1);
  }
}
