// Simulated frames for vision (utils/vision: vision_sim): the camera geometry built from the
// simulator's camera pose puts ground truth where the renderer drew it, and the pipeline with
// the simulator's colour table (config/vision/sim.ctable) finds what it projects to.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "SimTruth.hpp"
#include "SimWorld.hpp"
#include "WorldSetup.hpp"
#include "perception/vision/Vision.hpp"

using namespace vision;

namespace {

struct Shot {
  sim::YuvFrame frame;
  kinematics::CameraGeometry g;
  AbsCoord me;
  YuvImage image() const {
    YuvImage im;
    im.data = frame.yuyv.data();
    im.width = frame.width;
    im.height = frame.height;
    im.strideBytes = 2 * frame.width;
    im.camera = g.camera;
    return im;
  }
};

// The observer at (x, y) facing theta, head straight; the ball at (bx, by).
Shot shoot(sim::SimWorld& w, double x, double y, double theta, double bx, double by, sim::Camera cam) {
  w.placeBall(bx, by);
  w.placeRobot(0, x, y, theta, sim::standPose(1.0f));
  const sim::ObjectTruth r = w.groundTruth().at("robot0");  // a copy: the frame is a temporary
  Shot s;
  s.me = {static_cast<float>(r.x), static_cast<float>(r.y), static_cast<float>(r.heading), {}};
  s.g = tools::cameraGeometryFromSim(w.cameraPose(0, cam), s.me,
                                     cam == sim::Camera::Top ? kinematics::Camera::Top : kinematics::Camera::Bottom);
  s.frame = w.render(0, cam);
  return s;
}

std::shared_ptr<const ColourTable> simTable() {
  return std::make_shared<const ColourTable>(ColourTable::load(RUNSWIFT_SOURCE_DIR "/config/vision/sim.ctable"));
}

}  // namespace

TEST(SimFrames, GroundTruthProjectsOntoTheRenderedBall) {
  sim::SimWorld w(sim::loadSimulatorConfig(sim::defaultConfigPath()), sim::kickOffSetups(1));
  // 0.25 rad left of the robot's heading: a mirrored or rotated geometry would miss it.
  const double bx = -1000 + 600 * std::cos(0.45), by = 300 + 600 * std::sin(0.45);
  const Shot s = shoot(w, -1000, 300, 0.2, bx, by, sim::Camera::Bottom);
  const auto p = s.g.robotToPixel(kinematics::fieldToRobot(s.me, {static_cast<float>(bx), static_cast<float>(by), 28}));
  ASSERT_TRUE(p.has_value());
  ASSERT_TRUE(s.g.inImage(*p));
  EXPECT_LT(p->u, 200);  // well left of the centre column
  const int u = static_cast<int>(std::lround(p->u)), v = static_cast<int>(std::lround(p->v));
  std::uint8_t Y, U, V;
  s.frame.pixel(u, v, Y, U, V);
  EXPECT_GT(V - U, 80) << "not orange at the ball's projection (" << u << ", " << v << ")";
  // Beside the ball (more than its radius away): the carpet, green (V well under 128).
  s.frame.pixel(u + 60, v, Y, U, V);
  EXPECT_LT(V, 115);

  Vision vis(simTable());
  VisionFrame out;
  vis.process(s.image(), s.g, out);
  ASSERT_TRUE(out.ballSeen);
  EXPECT_NEAR(out.ball.centreU, p->u, 2.0f);
  EXPECT_NEAR(out.ball.centreV, p->v, 2.0f);
  ASSERT_TRUE(out.ball.rrValid);
  EXPECT_NEAR(out.ball.rr.distance, 600, 30);  // 5%: issue 6 asks for 10% out to 3 m
}

// Facing the yellow goal (+x) from 2.5 m, both posts in the top camera: the one at +y is on the
// image's left and is the left post as seen from the field (§4.15.4).
TEST(SimFrames, BothYellowPostsWithTheirSides) {
  const sim::SimConfig cfg = sim::loadSimulatorConfig(sim::defaultConfigPath());
  ASSERT_TRUE(cfg.field.yellowGoalAtPositiveX);
  sim::SimWorld w(cfg, sim::kickOffSetups(1));
  const Shot s = shoot(w, cfg.field.goalPostX() - 2500, 0, 0, -2000, 1500, sim::Camera::Top);
  Vision vis(simTable());
  VisionFrame out;
  vis.process(s.image(), s.g, out);
  EXPECT_FALSE(out.ballSeen);
  ASSERT_EQ(out.numPosts, 2);
  for (int i = 0; i < 2; ++i) {
    const PostDetection& p = out.posts[static_cast<std::size_t>(i)];
    EXPECT_EQ(p.colour, Yellow);
    const float y = p.box.left < 320 ? cfg.field.goalWidth / 2 : -cfg.field.goalWidth / 2;
    EXPECT_EQ(p.side, y > 0 ? PostSide::Left : PostSide::Right);
    const auto base = s.g.robotToPixel(kinematics::fieldToRobot(s.me, {cfg.field.goalPostX(), y, 0}));
    ASSERT_TRUE(base.has_value());
    EXPECT_NEAR(0.5f * static_cast<float>(p.box.left + p.box.right), base->u, 6.0f);
    EXPECT_NEAR(static_cast<float>(p.box.bottom), base->v, 8.0f);
  }
}
