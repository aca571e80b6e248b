// §4.10 field-edge detection on hand-made saliency images: the lines RANSAC keeps, and the
// field-edge row the region builder scans below. Built twice: with the candidate search's
// SSE2 path and (test_vision_field_edge_portable) without it.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <memory>

#include "perception/vision/FieldEdge.hpp"
#include "utils/XorShift32.hpp"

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
  // Every column white above the row top(x) gives and green below, then the field edge found.
  template <typename Top>
  void detectWithTops(Top top) {
    for (int x = 0; x < s->cols; ++x) column(x, top(x));
    detect();
  }
  void detectWithTop(int top) {
    detectWithTops([top](int) { return top; });
  }
  void detect(const VisionParams& p = VisionParams{}) { detectFieldEdge(*s, geo, p, edge); }
  float rowAt(int k, float x) const { return edge.lines[static_cast<std::size_t>(k)].rowAt(x); }
};

}  // namespace

#if defined(RUNSWIFT_VISION_NO_SIMD)
#define FIELD_EDGE_SUITE FieldEdgePortable
#else
#define FIELD_EDGE_SUITE FieldEdge
#endif

TEST(FIELD_EDGE_SUITE, StraightEdge) {
  Scene sc;
  sc.detectWithTop(40);
  ASSERT_EQ(sc.edge.numLines, 1);
  EXPECT_NEAR(sc.rowAt(0, 80), 40, 0.5);
  for (int x = 0; x < 160; x += 20) EXPECT_EQ(sc.edge.edgeRow[static_cast<std::size_t>(x)], 40) << x;
}

// A goal mouth: the carpet ends at row 40, but between the posts something white (the goalie,
// the net's foot) hides the carpet down to row 48 in 50 columns. Those 50 points fit a second
// line, parallel and lower; the field under both lines would start at row 48 everywhere and
// lose a ball lying between rows 40 and 48 (the real frames 125-135).
TEST(FIELD_EDGE_SUITE, ParallelLowerLineIsNotASecondEdge) {
  Scene sc;
  sc.detectWithTops([](int x) { return x >= 60 && x < 110 ? 48 : 40; });
  ASSERT_EQ(sc.edge.numLines, 1);
  EXPECT_NEAR(sc.rowAt(0, 80), 40, 0.5);
  EXPECT_EQ(sc.edge.edgeRow[20], 40);
  EXPECT_EQ(sc.edge.edgeRow[140], 40);
  EXPECT_EQ(sc.edge.edgeRow[80], 40);  // the goal mouth is scanned from the carpet's edge
}

// A far field corner: two edges meeting at a peak in column 80 (rows 60 - 0.4 x and
// 0.4 x - 4); both are kept and the field is below both.
TEST(FIELD_EDGE_SUITE, CornerKeepsBothLines) {
  Scene sc;
  sc.detectWithTops([](int x) { return static_cast<int>(std::lround(std::max(60 - 0.4 * x, 0.4 * x - 4))); });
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
TEST(FIELD_EDGE_SUITE, GreenAboveTheEdgeIsNotASecondEdge) {
  Scene sc;
  for (int x = 0; x < 160; ++x) {
    sc.column(x, 40);
    if (x < 40)
      for (int y = 10; y < 20; ++y) sc.s->px[static_cast<std::size_t>(x * MAX_SAL_ROWS + y)] = Green;
  }
  sc.detect();
  EXPECT_EQ(sc.edge.candidate[5], 10);
  ASSERT_EQ(sc.edge.numLines, 1);
  EXPECT_NEAR(sc.rowAt(0, 80), 40, 0.5);
}

// The head looking down at the carpet: green from the top row in every column, no edge in
// view. That is no field edge (whole image field), not an edge along the top row: projected,
// such an edge lay 0.4-1.5 m from the robot and moved its pose metres (the striker in the
// simulator). A corner's far columns may start green at the top too: they make no points.
TEST(FIELD_EDGE_SUITE, GreenFromTheTopRowIsNoEdge) {
  Scene sc;
  sc.detectWithTop(0);
  EXPECT_EQ(sc.edge.numLines, 0);
  EXPECT_TRUE(sc.edge.wholeImageIsField);
  EXPECT_EQ(sc.edge.edgeRow[80], 0);
}

// The halfway line 300 mm ahead of a robot in the centre circle looking at its feet: white
// in the top 6 rows, carpet below; the horizon is above the image. A line, not the edge.
TEST(FIELD_EDGE_SUITE, ALineAcrossTheTopOfADownwardViewIsNoEdge) {
  Scene sc;
  sc.detectWithTop(6);
  EXPECT_EQ(sc.edge.numLines, 0);
  EXPECT_TRUE(sc.edge.wholeImageIsField);
}

// The same white over green with the horizon in view, just above it: a far edge under a wall.
TEST(FIELD_EDGE_SUITE, WhiteOverGreenJustBelowAHorizonInViewIsAnEdge) {
  Scene sc;
  sc.geo.horizon.fill(2);
  sc.detectWithTop(8);
  ASSERT_EQ(sc.edge.numLines, 1);
  EXPECT_NEAR(sc.rowAt(0, 80), 8, 0.5);
}

TEST(FIELD_EDGE_SUITE, AnEdgeInHalfTheColumnsIgnoresTheGreenTopOfTheOthers) {
  Scene sc;
  sc.detectWithTops([](int x) { return x < 80 ? 0 : 30; });
  ASSERT_EQ(sc.edge.numLines, 1);
  EXPECT_NEAR(sc.rowAt(0, 120), 30, 0.5);
}

namespace {

// The candidate rule of §4.10 pixel by pixel (how FieldEdge.cpp first did it; it now searches
// a block at a time): the first greenRunToAccept greens in a row from the horizon on, before
// any Background, and not with black within blackLookahead rows below them.
int referenceCandidate(const std::uint8_t* col, int top, int rows, const VisionParams& p) {
  int cand = -1, run = 0;
  for (int y = top; y < rows; ++y) {
    const std::uint8_t c = col[y];
    if (c == Background) break;
    if (c == Green) {
      if (run == 0) cand = y;
      if (++run >= p.greenRunToAccept) {
        int yb = -1;
        for (int k = y + 1; k < std::min(rows, y + 1 + p.blackLookahead); ++k) {
          if (col[k] == Background) break;
          if (col[k] == Black) { yb = k; break; }
        }
        if (yb < 0) break;
        run = 0;
        cand = -1;
        y = yb;
      }
    } else {
      run = 0;
      cand = -1;
    }
  }
  return run < p.greenRunToAccept ? -1 : cand;
}

}  // namespace

// Random columns of green, black, background and other colours in stretches (so that green
// runs, black borders below them and the body all occur, and at every block offset), at every
// horizon row and for several run and lookahead lengths: the candidates equal the reference.
TEST(FIELD_EDGE_SUITE, CandidatesEqualThePixelByPixelRule) {
  rsrandom::XorShift32 rng{777};
  auto next = [&] { return rng.next(); };
  const Colour palette[] = {Green, Green, Green, Black, Black, White, Unclassified, Orange, Background};
  int checked = 0, found = 0;
  for (const int rows : {120, 60, MAX_SAL_ROWS, 37})
    for (const int accept : {2, 1, 3, 5})
      for (const int lookahead : {8, 0, 3, 20}) {
        Scene sc;
        sc.s->rows = sc.geo.rows = rows;
        VisionParams p;
        p.greenRunToAccept = accept;
        p.blackLookahead = lookahead;
        for (int x = 0; x < 160; ++x) {
          for (int y = 0; y < MAX_SAL_ROWS;) {  // past `rows` too: the scan must not look there
            const Colour c = palette[next() % 9];
            const int len = 1 + static_cast<int>(next() % (c == Background ? 40 : 6));
            for (int k = 0; k < len && y < MAX_SAL_ROWS; ++k, ++y) sc.s->px[static_cast<std::size_t>(x * MAX_SAL_ROWS + y)] = c;
          }
          sc.geo.horizon[static_cast<std::size_t>(x)] = static_cast<std::int16_t>(next() % (rows + 1));
        }
        sc.detect(p);
        for (int x = 0; x < 160; ++x) {
          const int want = referenceCandidate(sc.s->column(x), sc.geo.horizon[static_cast<std::size_t>(x)], rows, p);
          ASSERT_EQ(sc.edge.candidate[static_cast<std::size_t>(x)], want)
              << "column " << x << ", rows " << rows << ", run " << accept << ", lookahead " << lookahead;
          ++checked;
          found += want >= 0;
        }
      }
  EXPECT_GT(found, checked / 4);  // the columns exercise both outcomes
  EXPECT_LT(found, checked * 3 / 4);
}
