// §4.9 the saliency scan's histograms: counted 16 rows at a time after the scan (Saliency.cpp),
// those of HIST_COLOURS and Background must equal a plain count of the classified image, at every frame size up to the largest (where
// a row has 320 samples and a column 240), with odd column counts, and with the body painted.
// Built twice: with the scan's SSE2 path and (test_vision_saliency_portable) without it.
#include <gtest/gtest.h>

#include <cstdint>
#include <memory>
#include <vector>

#include "perception/vision/ColourTable.hpp"
#include "perception/vision/Saliency.hpp"
#include "utils/XorShift32.hpp"

using namespace vision;

namespace {

std::uint32_t next(std::uint32_t& s) {
  rsrandom::XorShift32 g{s};
  s = g.next();
  return s;
}

struct Case {
  int width, height;
  bool uniform;  // every pixel one class: the largest counts
  int bodyRow;   // first body row (camera), height: none
};

void check(const Case& k) {
  ColourTable t;
  std::uint32_t seed = 12345u + static_cast<std::uint32_t>(k.width);
  for (int i = 0; i < ColourTable::SIZE; ++i)
    t.cells()[i] = static_cast<std::uint8_t>(k.uniform ? static_cast<std::uint32_t>(White) : next(seed) % Background);
  std::vector<std::uint8_t> yuyv(static_cast<std::size_t>(2 * k.width * k.height));
  for (auto& b : yuyv) b = static_cast<std::uint8_t>(next(seed));
  YuvImage im;
  im.data = yuyv.data();
  im.width = k.width;
  im.height = k.height;
  im.strideBytes = 2 * k.width;
  SaliencyGeometry geo;
  geo.cols = k.width / SALIENCY_DENSITY;
  geo.rows = k.height / SALIENCY_DENSITY;
  geo.horizon.fill(0);
  geo.body.fill(static_cast<std::int16_t>((k.bodyRow + SALIENCY_DENSITY - 1) / SALIENCY_DENSITY));
  auto s = std::make_unique<Saliency>();
  buildSaliency(im, t, geo, *s);
  ASSERT_EQ(s->cols, geo.cols);
  ASSERT_EQ(s->rows, geo.rows);
  std::vector<std::vector<int>> xh(NUM_COLOURS, std::vector<int>(static_cast<std::size_t>(s->cols))),
      yh(NUM_COLOURS, std::vector<int>(static_cast<std::size_t>(s->rows)));
  for (int x = 0; x < s->cols; ++x)
    for (int y = 0; y < s->rows; ++y) {
      const Colour c = s->at(x, y);
      const Colour want = y >= geo.body[static_cast<std::size_t>(x)]
                              ? Background
                              : t.classifyWord(im.yuyvWord(x * SALIENCY_DENSITY, y * SALIENCY_DENSITY));
      ASSERT_EQ(c, want) << x << "," << y;
      ++xh[c][static_cast<std::size_t>(x)];
      ++yh[c][static_cast<std::size_t>(y)];
    }
  std::vector<Colour> counted(HIST_COLOURS.begin(), HIST_COLOURS.end());
  counted.push_back(Background);
  for (Colour c : counted) {
    for (int x = 0; x < s->cols; ++x)
      ASSERT_EQ(s->xHist[static_cast<std::size_t>(c)][static_cast<std::size_t>(x)], xh[static_cast<std::size_t>(c)][static_cast<std::size_t>(x)])
          << colourNames[static_cast<std::size_t>(c)] << " column " << x;
    for (int y = 0; y < s->rows; ++y)
      ASSERT_EQ(s->yHist[static_cast<std::size_t>(c)][static_cast<std::size_t>(y)], yh[static_cast<std::size_t>(c)][static_cast<std::size_t>(y)])
          << colourNames[static_cast<std::size_t>(c)] << " row " << y;
  }
}

}  // namespace

#if defined(RUNSWIFT_VISION_NO_SIMD)
#define SALIENCY_SUITE SaliencyPortable
#else
#define SALIENCY_SUITE Saliency
#endif

TEST(SALIENCY_SUITE, HistogramsCountTheClassifiedImage) { check({640, 480, false, 480}); }
TEST(SALIENCY_SUITE, HistogramsWithAnOddNumberOfColumns) { check({644, 120, false, 120}); }
TEST(SALIENCY_SUITE, HistogramsOfTheLargestFrameInOneColour) {
  check({SALIENCY_DENSITY * MAX_SAL_COLS, SALIENCY_DENSITY * MAX_SAL_ROWS, true, SALIENCY_DENSITY * MAX_SAL_ROWS});
}
TEST(SALIENCY_SUITE, HistogramsCountTheBodyAsBackground) { check({640, 480, false, 301}); }
TEST(SALIENCY_SUITE, HistogramsOfTheLargestFrameWithTheBody) {
  check({SALIENCY_DENSITY * MAX_SAL_COLS, SALIENCY_DENSITY * MAX_SAL_ROWS, true, 100});
}
