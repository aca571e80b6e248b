#include "perception/vision/Saliency.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace vision {

void computeSaliencyGeometry(const kinematics::CameraGeometry& g, int cols, int rows,
                             SaliencyGeometry& out) {
  out.cols = cols;
  out.rows = rows;
  const auto& h = g.horizon;
  for (int x = 0; x < cols; ++x) {
    const int u = x * SALIENCY_DENSITY;
    // §4.5: rows above the horizon cannot hold the field; the first saliency row whose
    // camera row is on or below it. No horizon: the camera looks straight up or down.
    int first = 0;
    if (h.exists) {
      const float r = h.rowAt(static_cast<float>(u));
      if (r == r) {  // not NaN
        const bool downIsBelow = h.side(static_cast<float>(u), r + 1.0f) < 0 || h.b == 0;
        if (downIsBelow)
          first = r < 0 ? 0 : r >= static_cast<float>(rows * SALIENCY_DENSITY) ? rows
                                 : static_cast<int>(std::ceil(r / SALIENCY_DENSITY));
        else  // the image is upside down: treat everything as candidate field
          first = 0;
      }
    } else {
      first = h.side(g.cx, g.cy) > 0 ? rows : 0;
    }
    out.horizon[static_cast<std::size_t>(x)] = static_cast<std::int16_t>(std::clamp(first, 0, rows));
    // §4.6: the body row of the saliency column's camera column.
    const int br = g.bodyRow[static_cast<std::size_t>(std::min(u, kinematics::CameraIntrinsics::MAX_WIDTH - 1))];
    out.body[static_cast<std::size_t>(x)] =
        static_cast<std::int16_t>(std::clamp((br + SALIENCY_DENSITY - 1) / SALIENCY_DENSITY, 0, rows));
  }
}

void buildSaliency(const YuvImage& im, const ColourTable& table, const SaliencyGeometry& geo,
                   Saliency& s) {
  const int cols = im.width / SALIENCY_DENSITY, rows = im.height / SALIENCY_DENSITY;
  s.cols = cols;
  s.rows = rows;
  for (auto& h : s.xHist) std::fill_n(h.data(), cols, 0);
  const std::uint8_t* lut = table.cells();
  std::uint8_t* px = s.px.data();
  // §4.9 optimisations: one 32-bit load per sample, pointer walking, and the row histogram
  // counted in four banks so consecutive pixels of one colour do not wait on each other's
  // increment. The body (§4.6) is painted afterwards, only in the columns that show it.
  for (int y = 0; y < rows; ++y) {
    const std::uint8_t* p = im.row(y * SALIENCY_DENSITY);
    // The frame is fresh from the camera's DMA, never in the cache: fetch the next sampled row
    // while this one is classified (a row is 20 cache lines; waiting on each would cost more
    // than the whole classification).
    const int rowBytes = 2 * SALIENCY_DENSITY * cols;
    if (y == 0)
      for (int k = 0; k < rowBytes; k += 64) __builtin_prefetch(im.row(std::min(1, rows - 1) * SALIENCY_DENSITY) + k);
    if (y + 2 < rows)
      for (int k = 0; k < rowBytes; k += 64) __builtin_prefetch(im.row((y + 2) * SALIENCY_DENSITY) + k);
    std::uint16_t bank[4][NUM_COLOURS] = {};
    std::uint8_t* out = px + y;
    for (int x = 0; x < cols; ++x, p += 2 * SALIENCY_DENSITY, out += MAX_SAL_ROWS) {
      std::uint32_t w;
      std::memcpy(&w, p, 4);
      const std::uint8_t c = lut[ColourTable::indexOfWord(w)];
      *out = c;
      ++s.xHist[c][static_cast<std::size_t>(x)];
      ++bank[x & 3][c];
    }
    for (int c = 0; c < NUM_COLOURS; ++c)
      s.yHist[static_cast<std::size_t>(c)][static_cast<std::size_t>(y)] =
          static_cast<std::uint16_t>(bank[0][c] + bank[1][c] + bank[2][c] + bank[3][c]);
  }
  // §4.9: below each column's body row the saliency image is Background, and the later
  // scans stop there. The histograms count it as Background too.
  for (int x = 0; x < cols; ++x) {
    for (int y = geo.body[static_cast<std::size_t>(x)]; y < rows; ++y) {
      std::uint8_t& c = px[x * MAX_SAL_ROWS + y];
      --s.xHist[c][static_cast<std::size_t>(x)];
      --s.yHist[c][static_cast<std::size_t>(y)];
      c = Background;
      ++s.xHist[Background][static_cast<std::size_t>(x)];
      ++s.yHist[Background][static_cast<std::size_t>(y)];
    }
  }
}

}  // namespace vision
