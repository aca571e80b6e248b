#include "perception/vision/Saliency.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>

// SSE2 is the most the scan uses unguarded (§1.3.2: the Nao's Geode has no SSE2 at all, so the
// portable path must stay); RUNSWIFT_VISION_NO_SIMD forces the portable path (its own test).
#if defined(__SSE2__) && !defined(RUNSWIFT_VISION_NO_SIMD)
#define RS_SALIENCY_SSE2 1
#include <emmintrin.h>
#endif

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

namespace {

// The colour table cells of the eight sampled pixels starting at `p` (one 64-byte stretch of
// a row: pixel k's Y0 U Y1 V at bytes 8k..8k+3), ColourTable::indexOfWord of each.
inline void cellIndices8(const std::uint8_t* p, std::uint32_t* idx) {
#if RS_SALIENCY_SSE2
  // Four at a time in SSE2: the same bits as indexOfWord, Y>>2 to 12-17, V>>2 to 6-11 and
  // U>>2 to 0-5 (SSE2 has no 32-bit multiply; its 16-bit multiply-add does). Six instructions for
  // four pixels where the scalar way takes six a pixel; with the gather of the sampled words
  // (every second 32-bit word) the stage went from 326k to 259k instructions a frame
  // (callgrind, buildSaliency inclusive) and 1-2 us faster: what remains is mostly waiting
  // for the frame.
  // U and V as 16-bit lanes: (Y0 + 256 U) >> 10 is U >> 2 and (Y1 + 256 V) >> 10 is V >> 2;
  // one multiply-add of the lane pair by (1, 64) puts them at bits 0-5 and 6-11. Y0 >> 2 to
  // 12-17 by a shift and a mask. Five operations for four pixels where the three masked
  // shifts took eight (callgrind: ~1 instruction a pixel less).
  const __m128i mY = _mm_set1_epi32(0x3F000), uv = _mm_set1_epi32(0x00400001);
  for (int h = 0; h < 2; ++h) {
    const __m128i a = _mm_loadu_si128(reinterpret_cast<const __m128i*>(p + 32 * h));
    const __m128i b = _mm_loadu_si128(reinterpret_cast<const __m128i*>(p + 32 * h + 16));
    // Words 0 and 2 of each: the sampled pixels' Y0 U Y1 V (words 1 and 3 are the pixels between).
    const __m128i w = _mm_castps_si128(_mm_shuffle_ps(_mm_castsi128_ps(a), _mm_castsi128_ps(b), _MM_SHUFFLE(2, 0, 2, 0)));
    const __m128i i = _mm_or_si128(_mm_and_si128(_mm_slli_epi32(w, 10), mY),
                                   _mm_madd_epi16(_mm_srli_epi16(w, 10), uv));
    _mm_store_si128(reinterpret_cast<__m128i*>(idx + 4 * h), i);
  }
#else
  for (int k = 0; k < 8; ++k) {
    std::uint32_t w;
    std::memcpy(&w, p + 8 * k, 4);
    idx[k] = ColourTable::indexOfWord(w);
  }
#endif
}

}  // namespace

void prefetchSaliencyStart(const YuvImage& im) {
  const int rows = im.height / SALIENCY_DENSITY, rowBytes = 2 * im.width;
  for (int y = 0; y < PREFETCH_ROWS && y < rows; ++y)
    for (int k = 0; k < rowBytes; k += 64) __builtin_prefetch(im.row(y * SALIENCY_DENSITY) + k);
}

namespace {

// §4.9 the histograms, counted from the classified columns after the scan, for HIST_COLOURS
// only. Counted in the scan (a 64-bit word of byte counters a column, one for the row, every
// class) they cost three instructions a pixel and their unpacking 25k a frame (callgrind).
void countHistograms(Saliency& s) {
  const int cols = s.cols, rows = s.rows;
  constexpr int NH = static_cast<int>(HIST_COLOURS.size());
  for (Colour c : HIST_COLOURS) {
    std::fill_n(s.xHist[c].begin(), cols, std::uint16_t{0});
    std::fill_n(s.yHist[c].begin(), rows, std::uint16_t{0});
  }
#if RS_SALIENCY_SSE2
  // The counted classes are three consecutive values: one range test finds the 16-row
  // stretches holding any of them, and most hold none (a column is mostly green and white).
  // Only those are counted, pixel by pixel from the comparison masks' bits.
  static_assert(Yellow + 1 == Blue && Blue + 1 == Red && HIST_COLOURS[0] == Yellow &&
                HIST_COLOURS[2] == Red, "HIST_COLOURS are Yellow, Blue, Red");
  static_assert(MAX_SAL_ROWS % 16 == 0, "a column is whole 16-byte vectors");
  const int nv = (rows + 15) / 16;
  // The last vector's bytes past `rows` are another frame's or zero: masked off.
  const int tailBits = rows - (nv - 1) * 16;
  const unsigned tailMask = tailBits >= 16 ? 0xFFFFu : (1u << tailBits) - 1;
  const __m128i lo = _mm_set1_epi8(static_cast<char>(Yellow)), span = _mm_set1_epi8(2);
  const __m128i keys[2] = {_mm_set1_epi8(static_cast<char>(Yellow)), _mm_set1_epi8(static_cast<char>(Blue))};
  // The counted classes' rows of a vector (a bit a row), and their counting.
  auto inRange = [&](__m128i px) {
    const __m128i d = _mm_sub_epi8(px, lo);  // 0..2 for the counted classes
    return _mm_cmpeq_epi8(_mm_min_epu8(d, span), d);
  };
  auto count = [&](int x, int v, __m128i px, unsigned any) {
    const unsigned yel = static_cast<unsigned>(_mm_movemask_epi8(_mm_cmpeq_epi8(px, keys[0]))) & any;
    const unsigned blu = static_cast<unsigned>(_mm_movemask_epi8(_mm_cmpeq_epi8(px, keys[1]))) & any;
    const unsigned masks[3] = {yel, blu, any & ~(yel | blu)};
    for (int h = 0; h < NH; ++h) {
      unsigned m = masks[h];
      if (!m) continue;
      const Colour c = HIST_COLOURS[static_cast<std::size_t>(h)];
      s.xHist[c][static_cast<std::size_t>(x)] = static_cast<std::uint16_t>(s.xHist[c][static_cast<std::size_t>(x)] + std::popcount(m));
      for (; m; m &= m - 1) ++s.yHist[c][static_cast<std::size_t>(16 * v + std::countr_zero(m))];
    }
  };
  for (int x = 0; x < cols; ++x) {
    const std::uint8_t* col = s.column(x);
    auto load = [&](int v) { return _mm_loadu_si128(reinterpret_cast<const __m128i*>(col + 16 * v)); };  // px is not 16-aligned
    int v = 0;
    // Two vectors a test (most pairs hold none), the last one alone with its mask.
    for (; v + 2 < nv; v += 2) {
      const __m128i a = load(v), b = load(v + 1);
      const __m128i ra = inRange(a), rb = inRange(b);
      if (!_mm_movemask_epi8(_mm_or_si128(ra, rb))) continue;
      if (const unsigned m = static_cast<unsigned>(_mm_movemask_epi8(ra))) count(x, v, a, m);
      if (const unsigned m = static_cast<unsigned>(_mm_movemask_epi8(rb))) count(x, v + 1, b, m);
    }
    for (; v < nv; ++v) {
      const __m128i a = load(v);
      const unsigned m = static_cast<unsigned>(_mm_movemask_epi8(inRange(a))) & (v == nv - 1 ? tailMask : 0xFFFFu);
      if (m) count(x, v, a, m);
    }
  }
#else
  std::array<std::int8_t, NUM_COLOURS> slot;
  slot.fill(-1);
  for (int h = 0; h < NH; ++h) slot[HIST_COLOURS[static_cast<std::size_t>(h)]] = static_cast<std::int8_t>(h);
  for (int x = 0; x < cols; ++x) {
    const std::uint8_t* col = s.column(x);
    for (int y = 0; y < rows; ++y) {
      const int h = slot[col[y]];
      if (h < 0) continue;
      const Colour c = HIST_COLOURS[static_cast<std::size_t>(h)];
      ++s.xHist[c][static_cast<std::size_t>(x)];
      ++s.yHist[c][static_cast<std::size_t>(y)];
    }
  }
#endif
}

}  // namespace

void buildSaliency(const YuvImage& im, const ColourTable& table, const SaliencyGeometry& geo,
                   Saliency& s) {
  const int cols = im.width / SALIENCY_DENSITY, rows = im.height / SALIENCY_DENSITY;
  s.cols = cols;
  s.rows = rows;
  const std::uint8_t* lut = table.cells();
  std::uint8_t* px = s.px.data();
  // The frame is fresh from the camera's DMA, never in the cache: row y + PREFETCH_ROWS is
  // fetched while row y is classified (a sampled row is 20 cache lines). One prefetch per
  // cache line consumed, interleaved with the classification, not the row's 20 prefetches in
  // a burst: a burst fills the core's miss buffers and the prefetches wait for them, and
  // nothing else retires meanwhile (a sampling profile put half the scan's time on the
  // instruction after the burst's prefetch). Interleaved, the fetches overlap the work: the
  // stage went from 37-40 to 29-32 us median (vision_bench, same machine, alternating runs).
  // The first rows are requested before the geometry is computed (prefetchSaliencyStart).
  prefetchSaliencyStart(im);
  for (int y = 0; y < rows; ++y) {
    const std::uint8_t* p = im.row(y * SALIENCY_DENSITY);
    // Past the last row the prefetches go to the row being read (already cached): no branch.
    const std::uint8_t* ahead = y + PREFETCH_ROWS < rows ? im.row((y + PREFETCH_ROWS) * SALIENCY_DENSITY) : p;
    std::uint8_t* out = px + y;
    int x = 0;
    // Eight sampled pixels are one 64-byte cache line of the row: one prefetch each.
    static_assert(2 * SALIENCY_DENSITY * 8 == 64, "eight sampled pixels a cache line");
    for (; x + 8 <= cols; x += 8) {
      __builtin_prefetch(ahead + 2 * SALIENCY_DENSITY * x);
      alignas(16) std::uint32_t idx[8];
      cellIndices8(p + 2 * SALIENCY_DENSITY * x, idx);
#if RS_SALIENCY_SSE2
      // The indices are read back from memory, one load each: GCC otherwise extracts them
      // from the registers (pshufd, punpckhdq, movd: two instructions a pixel, not one).
      asm volatile("" : : "m"(idx) : "memory");
#endif
#pragma GCC unroll 8
      for (int k = 0; k < 8; ++k) out[(x + k) * MAX_SAL_ROWS] = lut[idx[k]];
    }
    if (x < cols) __builtin_prefetch(ahead + 2 * SALIENCY_DENSITY * x);
    for (; x < cols; ++x) {
      std::uint32_t w;
      std::memcpy(&w, p + 2 * SALIENCY_DENSITY * x, 4);  // Y0 U Y1 V of pixel 4x
      out[x * MAX_SAL_ROWS] = lut[ColourTable::indexOfWord(w)];
    }
  }
  // §4.9: below each column's body row the saliency image is Background, and the later
  // scans stop there. Its histograms come from the body rows.
  static_assert(Background == 8 && NUM_COLOURS == 9, "Background is the last class");
  std::array<std::uint16_t, MAX_SAL_ROWS + 1> bodyStarts{};
  for (int x = 0; x < cols; ++x) {
    const int b = std::clamp<int>(geo.body[static_cast<std::size_t>(x)], 0, rows);
    std::memset(px + x * MAX_SAL_ROWS + b, Background, static_cast<std::size_t>(rows - b));
    s.xHist[Background][static_cast<std::size_t>(x)] = static_cast<std::uint16_t>(rows - b);
    ++bodyStarts[static_cast<std::size_t>(b)];
  }
  int inBody = 0;  // the columns whose body starts on or above row y
  for (int y = 0; y < rows; ++y) {
    inBody += bodyStarts[static_cast<std::size_t>(y)];
    s.yHist[Background][static_cast<std::size_t>(y)] = static_cast<std::uint16_t>(inBody);
  }
  countHistograms(s);
}

}  // namespace vision
