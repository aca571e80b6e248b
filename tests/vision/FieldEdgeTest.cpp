// §4.10 field-edge detection on hand-made saliency images: the lines RANSAC keeps, and the
// field-edge row the region builder scans below.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "perception/vision/FieldEdge.hpp"

using namespace vision;

namespace {

struct Scene {
  std::unique_ptr<Saliency> s = std::make_unique<Saliency>();
  SaliencyGeometry geo;
  FieldEdgeResult edge;
  Scene() {
    s->cols = geo.cols = 160;
    s->rows = geo.rows = 120;
    geo.horizon.fill(0);
    geo.body.fill(120);
  }
  // Column x: white (wall) above row `top`, green from there down.
  void column(int x, int top) {
    for (int y = 0; y < s->rows; ++y)
      s->px[static_cast<std::size_t>(x * MAX_SAL_ROWS + y)] = y < top ? White : Green;
  }
  float rowAt(int k, float x) const { return edge.lines[static_cast<std::size_t>(k)].rowAt(x); }
};

}  // namespace

TEST(FieldEdge, StraightEdge) {
  Scene sc;
  for (int x = 0; x < 160; ++x) sc.column(x, 40);
  detectFieldEdge(*sc.s, sc.geo, VisionParams{}, sc.edge);
  ASSERT_EQ(sc.edge.numLines, 1);
  EXPECT_NEAR(sc.rowAt(0, 80), 40, 0.5);
  for (int x = 0; x < 160; x += 20) EXPECT_EQ(sc.edge.edgeRow[static_cast<std::size_t>(x)], 40) << x;
}

// A goal mouth: the carpet ends at row 40, but between the posts something white (the goalie,
// the net's foot) hides the carpet down to row 48 in 50 columns. Those 50 points fit a second
// line, parallel and lower; the field under both lines would start at row 48 everywhere and
// lose a ball lying between rows 40 and 48 (the real frames 125-135).
TEST(FieldEdge, ParallelLowerLineIsNotASecondEdge) {
  Scene sc;
  for (int x = 0; x < 160; ++x) sc.column(x, x >= 60 && x < 110 ? 48 : 40);
  detectFieldEdge(*sc.s, sc.geo, VisionParams{}, sc.edge);
  ASSERT_EQ(sc.edge.numLines, 1);
  EXPECT_NEAR(sc.rowAt(0, 80), 40, 0.5);
  EXPECT_EQ(sc.edge.edgeRow[20], 40);
  EXPECT_EQ(sc.edge.edgeRow[140], 40);
  EXPECT_EQ(sc.edge.edgeRow[80], 40);  // the goal mouth is scanned from the carpet's edge
}

// A far field corner: two edges meeting at a peak in column 80 (rows 60 - 0.4 x and
// 0.4 x - 4); both are kept and the field is below both.
TEST(FieldEdge, CornerKeepsBothLines) {
  Scene sc;
  for (int x = 0; x < 160; ++x)
    sc.column(x, static_cast<int>(std::lround(std::max(60 - 0.4 * x, 0.4 * x - 4))));
  detectFieldEdge(*sc.s, sc.geo, VisionParams{}, sc.edge);
  ASSERT_EQ(sc.edge.numLines, 2);
  const int left = sc.rowAt(0, 10) > sc.rowAt(1, 10) ? 0 : 1;
  EXPECT_NEAR(sc.rowAt(left, 10), 56, 1.0);
  EXPECT_NEAR(sc.rowAt(1 - left, 150), 56, 1.0);
  EXPECT_NEAR(sc.edge.edgeRow[10], 56, 1);
  EXPECT_NEAR(sc.edge.edgeRow[80], 28, 1);
  EXPECT_NEAR(sc.edge.edgeRow[150], 56, 1);
}

// Green beyond the field (a neighbouring carpet, a green banner) above the edge in 40 columns:
// their first green is at row 10. Those points lie outside the field the first line bounds,
// so they make no second edge.
TEST(FieldEdge, GreenAboveTheEdgeIsNotASecondEdge) {
  Scene sc;
  for (int x = 0; x < 160; ++x) {
    sc.column(x, 40);
    if (x < 40)
      for (int y = 10; y < 20; ++y) sc.s->px[static_cast<std::size_t>(x * MAX_SAL_ROWS + y)] = Green;
  }
  detectFieldEdge(*sc.s, sc.geo, VisionParams{}, sc.edge);
  EXPECT_EQ(sc.edge.candidate[5], 10);
  ASSERT_EQ(sc.edge.numLines, 1);
  EXPECT_NEAR(sc.rowAt(0, 80), 40, 0.5);
}
