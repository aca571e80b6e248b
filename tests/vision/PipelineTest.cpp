// The pipeline on synthetic frames with known objects (§4.9-4.15): the ball's circle, a goal
// post's base, the field edge, the half-height (row step 2) path, and no ball where none is.
#include <gtest/gtest.h>

#include <cmath>

#include "SyntheticFrame.hpp"
#include "perception/vision/Vision.hpp"

using namespace vision;
using vtest::Frame;

namespace {

// A wall (white) above a field edge at row 160, a white field line, a ball, a blue post.
Frame scene(bool withBall) {
  Frame f(640, 480, vtest::GREEN);
  f.rect(0, 0, 639, 159, vtest::WHITE);
  f.rect(0, 330, 639, 341, vtest::WHITE);
  f.rect(100, 0, 121, 199, vtest::BLUE);
  if (withBall) f.disc(380.3f, 260.6f, 24.0f, vtest::ORANGE);
  return f;
}

}  // namespace

TEST(Pipeline, FindsTheBallPostAndFieldEdge) {
  const Frame f = scene(true);
  Vision vis(vtest::table());
  VisionFrame out;
  StageTimes times;
  vis.process(f.image(), vtest::geometry(20), out, &times);
  ASSERT_TRUE(out.ballSeen);
  EXPECT_NEAR(out.ball.centreU, 380.3f, 1.0f);
  EXPECT_NEAR(out.ball.centreV, 260.6f, 1.0f);
  EXPECT_NEAR(out.ball.radiusPx, 24.0f, 1.5f);
  EXPECT_TRUE(out.ball.rrValid);
  EXPECT_GT(out.ball.rr.distance, 0);
  EXPECT_LT(out.ball.rr.heading, 0);  // right of the image centre: to the robot's right
  EXPECT_GT(out.ball.rr.var[0], 0);

  ASSERT_EQ(out.numPosts, 1);
  const PostDetection& p = out.posts[0];
  EXPECT_EQ(p.colour, Blue);
  EXPECT_NEAR(0.5f * static_cast<float>(p.box.left + p.box.right), 110.5f, 3.0f);
  EXPECT_NEAR(p.box.bottom, 199, 4);
  EXPECT_TRUE(p.bottomSeen);
  EXPECT_FALSE(p.topSeen);  // cut by the image top
  EXPECT_FALSE(p.distanceFromWidth);
  EXPECT_GT(p.rr.heading, 0);  // left of centre

  ASSERT_GE(out.numEdges, 1);
  // The edge is the row-160 boundary: t1 u + t2 v + t3 = 0 at v ~ 160 across the image.
  const auto& e = out.edges[0];
  EXPECT_NEAR(-(e.t1 * 320 + e.t3) / e.t2, 160.0f, 4.0f);
  EXPECT_TRUE(e.groundValid);
  EXPECT_GT(out.numLinePoints, 0);
  EXPECT_LE(out.numLinePoints, VisionFrame::MAX_FIELD_LINE_POINTS);
  for (int i = 0; i < out.numLinePoints; ++i) EXPECT_NEAR(out.linePoints[static_cast<std::size_t>(i)].v, 336, 12);
  std::int64_t total = 0;
  for (auto ns : times.ns) total += ns;
  EXPECT_GT(total, 0);
}

TEST(Pipeline, HalfHeightFrameGivesTheSameBall) {
  const Frame f = scene(true);
  const auto half = f.halfHeight();
  YuvImage im;
  im.data = half.data();
  im.width = 640;
  im.height = 480;  // camera rows
  im.rowStep = 2;
  im.strideBytes = 1280;
  Vision vis(vtest::table());
  VisionFrame out;
  vis.process(im, vtest::geometry(20), out);
  ASSERT_TRUE(out.ballSeen);
  EXPECT_NEAR(out.ball.centreU, 380.3f, 1.0f);
  EXPECT_NEAR(out.ball.centreV, 260.6f, 1.5f);
  EXPECT_NEAR(out.ball.radiusPx, 24.0f, 2.0f);
  EXPECT_EQ(out.numPosts, 1);
}

TEST(Pipeline, NoBallWithoutOrange) {
  const Frame f = scene(false);
  Vision vis(vtest::table());
  VisionFrame out;
  vis.process(f.image(), vtest::geometry(20), out);
  EXPECT_FALSE(out.ballSeen);
}

TEST(Pipeline, RedBandIsNotABall) {
  // A robot: a white body from the field edge down with a red band; no orange anywhere.
  Frame f = scene(false);
  f.rect(250, 120, 330, 300, vtest::WHITE);
  f.rect(250, 180, 330, 200, vtest::RED);
  Vision vis(vtest::table());
  VisionFrame out;
  vis.process(f.image(), vtest::geometry(20), out);
  EXPECT_FALSE(out.ballSeen);
}

TEST(Pipeline, BodyRowsBecomeBackground) {
  const Frame f = scene(true);
  auto g = vtest::geometry(20);
  for (int u = 0; u < 640; ++u) g.bodyRow[static_cast<std::size_t>(u)] = 400;  // the body below row 400
  Vision vis(vtest::table());
  VisionFrame out;
  vis.process(f.image(), g, out);
  const Saliency& s = vis.saliency();
  EXPECT_EQ(s.at(10, 100), Background);
  EXPECT_EQ(s.at(10, 99), Green);
  EXPECT_EQ(s.xHist[Background][10], s.rows - 100);
  EXPECT_TRUE(out.ballSeen);
}

// §4.6: the robot's own shoulder in front of a post's lower part (the head turned far to one
// side) ends the scan down at the shoulder's edge; that row is not the post's base, whose
// kinematics would put the post too far.
TEST(Pipeline, APostBaseHiddenByTheRobotsOwnBodyIsNotTakenForItsBase) {
  // The post's base is at row 199; the shoulder covers it from `shoulderRow` down.
  for (const int shoulderRow : {180, 150}) {  // below the field edge (row 160), and over it
    SCOPED_TRACE(shoulderRow);
    Frame f = scene(false);
    f.rect(60, shoulderRow, 170, 479, vtest::WHITE);
    auto g = vtest::geometry(20);
    for (int u = 60; u <= 170; ++u) g.bodyRow[static_cast<std::size_t>(u)] = static_cast<std::uint16_t>(shoulderRow);
    Vision vis(vtest::table());
    VisionFrame out;
    vis.process(f.image(), g, out);
    ASSERT_EQ(out.numPosts, 1);
    const PostDetection& p = out.posts[0];
    EXPECT_NEAR(p.box.bottom, shoulderRow - 1, 4);  // where the scan stopped: the shoulder's edge
    EXPECT_FALSE(p.bottomSeen);
    EXPECT_TRUE(p.distanceFromWidth);  // 22 px of a 100 mm post, not the ground under that row
    const auto atShoulder = g.pixelToRR(110.5f, static_cast<float>(shoulderRow - 1));
    ASSERT_TRUE(atShoulder);
    EXPECT_NE(p.rr.distance, atShoulder->distance);
  }
  // The fault without the body rows: the shoulder's edge below the field edge is taken for the
  // base, 20 rows above the true one, and kinematics puts the post that much further.
  Frame f = scene(false);
  f.rect(60, 180, 170, 479, vtest::WHITE);
  Vision vis(vtest::table());
  VisionFrame plain;
  vis.process(f.image(), vtest::geometry(20), plain);
  ASSERT_EQ(plain.numPosts, 1);
  EXPECT_TRUE(plain.posts[0].bottomSeen);
  EXPECT_NEAR(plain.posts[0].box.bottom, 179, 4);
}

TEST(Pipeline, RejectsMalformedFramesAndMismatchedGeometry) {
  const Frame f = scene(true);
  Vision vis(vtest::table());
  VisionFrame out;
  YuvImage bad = f.image();
  bad.strideBytes = 10;
  EXPECT_THROW(vis.process(bad, vtest::geometry(20), out), std::invalid_argument);
  EXPECT_THROW(vis.process(f.image(), vtest::geometry(20, 320, 240), out), std::invalid_argument);
  EXPECT_THROW(Vision(nullptr), std::invalid_argument);
}
