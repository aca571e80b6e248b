// §4.11 the region builder on hand-made saliency images.
#include <gtest/gtest.h>

#include "perception/vision/RegionBuilder.hpp"

using namespace vision;

namespace {

struct Scene {
  Saliency s;
  FieldEdgeResult edge;
  RegionResult r;
  Scene() {
    s.cols = 40;
    s.rows = 30;
    for (int x = 0; x < s.cols; ++x)
      for (int y = 0; y < s.rows; ++y) s.px[static_cast<std::size_t>(x * MAX_SAL_ROWS + y)] = Green;
    edge.edgeRow.fill(0);
  }
  void paint(int x0, int y0, int x1, int y1, Colour c) {
    for (int x = x0; x <= x1; ++x)
      for (int y = y0; y <= y1; ++y) s.px[static_cast<std::size_t>(x * MAX_SAL_ROWS + y)] = c;
  }
  int live(RegionType t) const {
    int n = 0;
    for (int i = 0; i < r.numRegions; ++i) n += !r.regions[static_cast<std::size_t>(i)].deleted && r.regions[static_cast<std::size_t>(i)].type == t;
    return n;
  }
};

}  // namespace

TEST(RegionBuilder, BallAndLineStaySeparate) {
  Scene sc;
  sc.paint(5, 20, 30, 21, White);   // a horizontal line
  sc.paint(14, 14, 18, 19, Orange);  // a ball resting on it
  RegionBuilder b;
  b.build(sc.s, sc.edge, VisionParams{}, sc.r);
  ASSERT_EQ(sc.live(RegionType::Ball), 1);
  EXPECT_GE(sc.live(RegionType::FieldLine), 1);
  for (int i = 0; i < sc.r.numRegions; ++i) {
    const Region& g = sc.r.regions[static_cast<std::size_t>(i)];
    if (g.deleted || g.type != RegionType::Ball) continue;
    EXPECT_EQ(g.minX, 14);
    EXPECT_EQ(g.maxX, 18);
    EXPECT_EQ(g.minY, 14);
    EXPECT_EQ(g.maxY, 19);
    EXPECT_EQ(g.count[Orange], 30);
    EXPECT_EQ(g.count[White], 0);
  }
}

TEST(RegionBuilder, ARunTouchingTwoRegionsMergesThem) {
  // A U shape: two vertical arms joined by a bottom bar; the bar's first column touches both.
  Scene sc;
  sc.paint(10, 5, 12, 8, White);
  sc.paint(10, 12, 12, 15, White);
  sc.paint(13, 5, 13, 15, White);  // one run spanning both arms' rows
  VisionParams p;
  p.runLengthRatio = 100;  // this test is about merging, not the run-length rule
  RegionBuilder b;
  b.build(sc.s, sc.edge, p, sc.r);
  int live = 0, merged = 0;
  for (int i = 0; i < sc.r.numRegions; ++i) {
    const Region& g = sc.r.regions[static_cast<std::size_t>(i)];
    if (g.deleted) {
      ++merged;
      continue;
    }
    ++live;
    EXPECT_EQ(g.minY, 5);
    EXPECT_EQ(g.maxY, 15);
    EXPECT_EQ(g.numRuns, 7);
    int runs = 0;
    for (int ri = g.firstRun; ri >= 0; ri = sc.r.runs[static_cast<std::size_t>(ri)].next) ++runs;
    EXPECT_EQ(runs, 7);  // the spliced run list holds every run
  }
  EXPECT_EQ(live, 1);
  EXPECT_EQ(merged, 1);
}

TEST(RegionBuilder, ShortUnclassifiedRunsAtTheEdgeAreDropped) {
  Scene sc;
  sc.paint(0, 0, 39, 2, Unclassified);  // field-edge jitter: 3 px of unclassified at the top
  RegionBuilder b;
  b.build(sc.s, sc.edge, VisionParams{}, sc.r);
  EXPECT_EQ(sc.r.numRegions, 0);
}

TEST(RegionBuilder, RunsEndOnTwoGreensButNotOne) {
  Scene sc;
  sc.paint(20, 3, 20, 6, White);
  sc.paint(20, 7, 20, 7, Green);   // one green inside: the run goes on
  sc.paint(20, 8, 20, 10, White);
  RegionBuilder b;
  b.build(sc.s, sc.edge, VisionParams{}, sc.r);
  ASSERT_EQ(sc.r.numRuns, 1);
  EXPECT_EQ(sc.r.runs[0].startY, 3);
  EXPECT_EQ(sc.r.runs[0].endY, 10);
}

// The field is skipped eight saliency pixels at a time (RegionBuilder.cpp skipGreen): a run
// must start exactly where the green ends, at every offset within a word and next to the
// image bottom, and a column that is green to the bottom has no run.
TEST(RegionBuilder, RunsStartWhereTheGreenEnds) {
  for (int start = 0; start < 30; ++start) {
    Scene sc;
    sc.s.cols = 12;
    for (int x = 0; x < 12; ++x) sc.paint(x, start, x, start, White);  // a one-row line
    RegionBuilder b;
    b.build(sc.s, sc.edge, VisionParams{}, sc.r);
    ASSERT_EQ(sc.r.numRuns, 12) << "line at row " << start;
    for (int i = 0; i < sc.r.numRuns; ++i) {
      EXPECT_EQ(sc.r.runs[static_cast<std::size_t>(i)].startY, start);
      EXPECT_EQ(sc.r.runs[static_cast<std::size_t>(i)].endY, start);
    }
  }
  Scene sc;
  RegionBuilder b;
  b.build(sc.s, sc.edge, VisionParams{}, sc.r);
  EXPECT_EQ(sc.r.numRuns, 0);
}
