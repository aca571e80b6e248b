// §4.13 robots on hand-made saliency images. Stage 1: a robot whose band is above the field
// edge (so above the region the region builder grew) is found by the search above the region,
// with the band's whole width. Stage 2 (issue 17): a robot is reported from its blobs of band
// colour where a robot can be (feet on the field under them, the field hidden up to the edge,
// the colours spanning a robot's height at the feet's distance), and not where it cannot: the
// same colours lying on the field, a goal post, colours far too high for the distance.
#include <gtest/gtest.h>

#include <algorithm>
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
  const int feet = sc.row(d), head = sc.row(d, 560), band = sc.row(d, 300), bandEnd = sc.row(d, 265);
  ASSERT_LT(head, sc.edgeRow) << "the head reaches above the field edge";
  ASSERT_LT(feet, 118);
  ASSERT_GT(band - head, 10) << head << " " << band << " " << feet;
  sc.paint(70, head, 85, feet - 1, White);
  sc.paint(72, band, 83, bandEnd, Blue);   // the waistband, 265-300 mm up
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

// Issue 17, third pass: what a Nao must look like besides its colours.
namespace {

// A robot standing `d` mm ahead: white from its head to its feet, `x0..x0+15` wide.
struct Nao {
  int feet, head, band, bandEnd;
  Nao(Scene& sc, float d, int x0) {
    feet = sc.row(d), head = sc.row(d, 560), band = sc.row(d, 300), bandEnd = sc.row(d, 265);
    sc.paint(std::max(0, x0), head, x0 + 15, feet - 1, White);
  }
};

float nearestWholeRobot(Scene& sc) {
  float d = 1500;
  while (sc.row(d, 560) < 2) d += 250;
  return d;
}

}  // namespace

TEST(RobotDetector, ScatteredRedIsShadeNotARedBand) {
  // A blue-banded robot whose shaded parts the table calls red: more red pixels than blue,
  // but single ones spread over the body. The team is blue (the code before: red).
  Scene sc;
  const Nao n(sc, nearestWholeRobot(sc), 70);
  sc.paint(72, n.band, 83, n.bandEnd, Blue);
  int red = 0;
  for (int y = n.head; y < n.feet - 1; y += 3)
    for (int x = 70 + (y % 2); x <= 85; x += 3) sc.paint(x, y, x, y, Red), ++red;
  ASSERT_GT(red, 12 * (n.bandEnd - n.band + 1)) << "more red than blue";
  const VisionFrame out = sc.run();
  ASSERT_EQ(out.numRobots, 1);
  EXPECT_EQ(out.robots[0].team, Blue);
}

TEST(RobotDetector, ScatteredRedAloneIsNoRobot) {
  Scene sc;
  const Nao n(sc, nearestWholeRobot(sc), 70);
  for (int y = n.head; y < n.feet - 1; y += 3)
    for (int x = 70 + (y % 2); x <= 85; x += 3) sc.paint(x, y, x, y, Red);
  EXPECT_EQ(sc.run().numRobots, 0);
}

TEST(RobotDetector, ColoursOverGreenWithoutAWhiteBodyAreNoRobot) {
  // A 2009 Nao's trim (head, band, feet) over a dark (green-classed) object instead of a
  // white shell: a case at the field's edge, not a robot.
  Scene sc;
  Nao n(sc, nearestWholeRobot(sc), 70);
  sc.paint(70, n.head, 85, n.feet - 1, Green);
  sc.paint(72, n.band, 83, n.bandEnd, Blue);
  sc.paint(75, n.head, 80, n.head + 1, Blue);
  sc.paint(71, n.feet - 2, 84, n.feet - 1, Blue);  // and trim at its foot
  EXPECT_EQ(sc.run().numRobots, 0);
}

TEST(RobotDetector, ASliverAtTheSideBorderIsNoRobot) {
  // A robot's band and body cut by the left border: 14 columns (under a quarter of its
  // height) are too little to be told from a curtain's or a wall's edge (the code before
  // reported it); 24 columns of it are reported.
  for (const int cols : {14, 24}) {
    Scene sc;
    const Nao n(sc, nearestWholeRobot(sc), cols - 16);
    sc.paint(0, n.head, cols - 1, n.feet - 1, White);
    sc.paint(0, n.band, cols - 1, n.bandEnd, Blue);
    EXPECT_EQ(sc.run().numRobots, cols == 14 ? 0 : 1) << cols << " columns";
  }
}

TEST(RobotDetector, AFewScatteredSpecksAreNoRobotAFewSolidOnesAreABand) {
  // Issue 17, second pass: five blue pixels over a robot-sized white patch, a robot 28
  // saliency rows tall there (under 0.8% of its height squared): scattered over 16-50 times
  // their area they are the background's specks (real frames 014, 042, 043, 116; the code
  // before reported them); as one solid patch they are a far or half-hidden band, reported.
  for (const bool solid : {false, true}) {
    Scene sc;
    const VisionParams p;
    float d = 1500;
    while (sc.row(d) - sc.row(d, p.robotHeightMm) > 28) d += 100;
    const int expH = sc.row(d) - sc.row(d, p.robotHeightMm);
    const Nao n(sc, d, 70);
    ASSERT_GE(n.head, 2);
    ASSERT_LT(5.0f, p.robotFewColourOfHeightSq * static_cast<float>(expH * expH)) << expH;
    ASSERT_GE(5.0f, p.robotMinColourOfHeightSq * static_cast<float>(expH * expH)) << expH;
    if (solid) {
      sc.paint(76, n.head + 2, 80, n.head + 2, Blue);
    } else {
      const int specks[5][2] = {{72, 1}, {76, 4}, {80, 7}, {84, 2}, {74, 10}};
      for (const auto& k : specks) sc.paint(k[0], n.head + k[1], k[0], n.head + k[1], Blue);
    }
    EXPECT_EQ(sc.run().numRobots, solid ? 1 : 0) << (solid ? "solid" : "scattered") << ", d " << d;
  }
}
