// §4.13 robots on hand-made saliency images. Stage 1: a robot whose band is above the field
// edge (so above the region the region builder grew) is found by the search above the region,
// with the band's whole width. Stage 2 (issue 17): a robot is reported from its blobs of band
// colour where a robot can be (feet on the field under them, the field hidden up to the edge,
// the colours spanning a robot's height at the feet's distance), and not where it cannot: the
// same colours lying on the field, a goal post, colours far too high for the distance.
#include <gtest/gtest.h>

#include <memory>

#include "SyntheticFrame.hpp"
#include "perception/vision/RegionBuilder.hpp"
#include "perception/vision/RobotDetector.hpp"

using namespace vision;

namespace {

struct Scene {
  kinematics::CameraGeometry g = vtest::geometry(5);
  std::unique_ptr<Saliency> s = std::make_unique<Saliency>();
  FieldEdgeResult edge;
  int edgeRow;
  Scene() {
    s->cols = 160;
    s->rows = 120;
    edgeRow = row(7000);  // the field's far edge 7 m ahead, a white wall beyond
    paint(0, 0, 159, 119, Green);
    paint(0, 0, 159, edgeRow - 1, White);
    edge.edgeRow.fill(static_cast<std::int16_t>(edgeRow));
  }
  void paint(int x0, int y0, int x1, int y1, Colour c) {
    for (int x = x0; x <= x1; ++x)
      for (int y = y0; y <= y1; ++y) s->px[static_cast<std::size_t>(x * MAX_SAL_ROWS + y)] = c;
  }
  void histograms() {
    for (auto& h : s->xHist) h.fill(0);
    for (int x = 0; x < s->cols; ++x)
      for (int y = 0; y < s->rows; ++y) ++s->xHist[s->at(x, y)][static_cast<std::size_t>(x)];
  }
  VisionFrame run() {
    histograms();
    VisionFrame det, out;
    detectRobotsStage2(*s, edge, det, g, VisionParams{}, out);
    return out;
  }
  // The saliency row of the ground `mm` ahead, and of a point `z` mm up there.
  int row(float mm, float z = 0) const { return static_cast<int>(g.robotToPixel({mm, 0, z})->v) / 4; }
};

}  // namespace

TEST(RobotDetector, BandAboveTheRegionKeepsItsWidth) {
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
}

TEST(RobotDetector, RobotStandingOnTheFieldIsReportedWithItsFeet) {
  Scene sc;
  float d = 1500;  // mm ahead: the nearest where the whole robot is in view
  while (sc.row(d, 560) < 2) d += 250;
  const int feet = sc.row(d), head = sc.row(d, 560), band = sc.row(d, 280);
  ASSERT_LT(head, sc.edgeRow) << "the head reaches above the field edge";
  ASSERT_LT(feet, 118);
  ASSERT_GT(band - head, 10) << head << " " << band << " " << feet;
  sc.paint(70, head, 85, feet - 1, White);
  sc.paint(72, band - 1, 83, band, Blue);  // the waistband
  sc.paint(75, head, 80, head + 1, Blue);  // trim on the head
  const VisionFrame out = sc.run();
  ASSERT_EQ(out.numRobots, 1);
  const RobotDetection& r = out.robots[0];
  EXPECT_EQ(r.team, Blue);
  EXPECT_NEAR(r.box.bottom, feet * 4, 8);
  EXPECT_LE(r.box.left, 75 * 4);
  EXPECT_GE(r.box.right, 80 * 4);
  ASSERT_TRUE(r.rrValid);
  EXPECT_NEAR(r.rr.distance, d, 0.1 * d);
  EXPECT_FALSE(r.touchesBottom);
}

TEST(RobotDetector, ColoursOnTheFieldAreNoRobot) {
  Scene sc;
  const int y = sc.row(1000);
  sc.paint(60, y, 66, y + 4, Red);  // a reddish blob with green all round: a ball's rim
  sc.paint(100, 100, 159, 119, Red);  // the observer's own arm at the bottom
  EXPECT_EQ(sc.run().numRobots, 0);
}

TEST(RobotDetector, GoalPostAndColoursTooHighAreNoRobot) {
  Scene sc;
  const int base = sc.row(3000);
  sc.paint(40, 2, 42, base, Blue);  // a post: tall and narrow
  // A blue blob on the wall far above where a robot standing at its "feet" could reach: a
  // distance where the height from the feet to row 3 is over twice a robot's.
  float d = 1000;
  while (d < 6500 && (sc.row(d) - 3) < 2 * (sc.row(d) - sc.row(d, 580))) d += 250;
  ASSERT_LT(d, 6500);
  const int feet = sc.row(d);
  sc.paint(100, 3, 110, feet - 1, White);
  sc.paint(104, 3, 106, 4, Blue);
  EXPECT_EQ(sc.run().numRobots, 0);
}
