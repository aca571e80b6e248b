// §4.13 robots on a hand-made saliency image: a robot whose band is above the field edge (so
// above the region the region builder grew) is found by the search above the region, with the
// band's whole width, and reported (stage 2 keeps robots whose colours are not all in one
// side fifth).
#include <gtest/gtest.h>

#include <memory>

#include "perception/vision/RegionBuilder.hpp"
#include "perception/vision/RobotDetector.hpp"

using namespace vision;

TEST(RobotDetector, BandAboveTheRegionKeepsItsWidthAndTheRobotIsReported) {
  auto s = std::make_unique<Saliency>();
  s->cols = 40;
  s->rows = 30;
  auto paint = [&](int x0, int y0, int x1, int y1, Colour c) {
    for (int x = x0; x <= x1; ++x)
      for (int y = y0; y <= y1; ++y) s->px[static_cast<std::size_t>(x * MAX_SAL_ROWS + y)] = c;
  };
  paint(0, 0, 39, 29, Green);
  paint(0, 0, 39, 9, Black);     // beyond the field edge at row 10
  paint(15, 0, 24, 20, White);   // the robot, from above the edge down to its feet
  paint(16, 5, 23, 7, Red);      // its band, above the rows the region builder scans
  FieldEdgeResult edge;
  edge.edgeRow.fill(10);
  const VisionParams p;
  auto regions = std::make_unique<RegionResult>();
  RegionBuilder().build(*s, edge, p, *regions);
  RobotStage1 st1;
  detectRobotsStage1(*s, edge, *regions, p, st1);
  ASSERT_EQ(st1.num, 1);
  EXPECT_EQ(st1.robots[0].team, Red);
  EXPECT_EQ(st1.robots[0].robotColours.left, 16);
  EXPECT_EQ(st1.robots[0].robotColours.right, 23);
  VisionFrame det;
  kinematics::CameraGeometry g;
  VisionFrame out;
  detectRobotsStage2(st1, det, s->rows, g, out);
  ASSERT_EQ(out.numRobots, 1);
  EXPECT_EQ(out.robots[0].team, Red);
  EXPECT_LE(out.robots[0].box.left, 15 * SALIENCY_DENSITY);
  EXPECT_GE(out.robots[0].box.right, 24 * SALIENCY_DENSITY);
}
