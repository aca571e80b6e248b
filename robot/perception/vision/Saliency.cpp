#include "perception/vision/Saliency.hpp"

#include <algorithm>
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
  // U>>2 to 0-5, by shifts and masks (SSE2 has no 32-bit multiply). Six instructions for
  // four pixels where the scalar way takes six a pixel; with the gather of the sampled words
  // (every second 32-bit word) the stage went from 326k to 259k instructions a frame
  // (callgrind, buildSaliency inclusive) and 1-2 us faster: what remains is mostly waiting
  // for the frame.
  const __m128i mY = _mm_set1_epi32(0x3F000), mV = _mm_set1_epi32(0xFC0), mU = _mm_set1_epi32(0x3F);
  for (int h = 0; h < 2; ++h) {
    const __m128i a = _mm_loadu_si128(reinterpret_cast<const __m128i*>(p + 32 * h));
    const __m128i b = _mm_loadu_si128(reinterpret_cast<const __m128i*>(p + 32 * h + 16));
    // Words 0 and 2 of each: the sampled pixels' Y0 U Y1 V (words 1 and 3 are the pixels between).
    const __m128i w = _mm_castps_si128(_mm_shuffle_ps(_mm_castsi128_ps(a), _mm_castsi128_ps(b), _MM_SHUFFLE(2, 0, 2, 0)));
    const __m128i i = _mm_or_si128(_mm_and_si128(_mm_slli_epi32(w, 10), mY),
                                   _mm_or_si128(_mm_and_si128(_mm_srli_epi32(w, 20), mV),
                                                _mm_and_si128(_mm_srli_epi32(w, 10), mU)));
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

void buildSaliency(const YuvImage& im, const ColourTable& table, const SaliencyGeometry& geo,
                   Saliency& s) {
  const int cols = im.width / SALIENCY_DENSITY, rows = im.height / SALIENCY_DENSITY;
  s.cols = cols;
  s.rows = rows;
  const std::uint8_t* lut = table.cells();
  std::uint8_t* px = s.px.data();
  // §4.9 optimisations. The histograms are counted in registers, not memory: a pixel of
  // class c adds 1 << 8c to a 64-bit word, one byte a class. The table holds only the eight
  // classes Unclassified..Black (Background is the body, painted below, never a table cell:
  // ColourTable::parse checks it), so eight bytes hold them all. A row's word counts at most
  // 160 pixels (every second one: two words alternate) and a column's at most 240 rows, so
  // no byte overflows; they are unpacked once per row and once per frame. Incrementing
  // counters in memory instead costs two instructions more a pixel, and consecutive pixels of
  // one colour would wait on each other's store.
  static constexpr std::array<std::uint64_t, NUM_COLOURS> INC = {
      1ull << 0, 1ull << 8, 1ull << 16, 1ull << 24, 1ull << 32, 1ull << 40, 1ull << 48, 1ull << 56, 0};
  static_assert(Background == 8 && NUM_COLOURS == 9, "one byte a class in a 64-bit word");
  static_assert(MAX_SAL_ROWS <= 255 && MAX_SAL_COLS <= 2 * 255, "histogram bytes must not overflow");
  std::array<std::uint64_t, MAX_SAL_COLS> colCount{};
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
    std::uint64_t even = 0, odd = 0;
    auto classify = [&](int x) {
      std::uint32_t w;
      std::memcpy(&w, p + 2 * SALIENCY_DENSITY * x, 4);  // Y0 U Y1 V of pixel 4x
      const std::uint8_t c = lut[ColourTable::indexOfWord(w)];
      out[x * MAX_SAL_ROWS] = c;
      return INC[c];
    };
    auto four = [&](int x) {  // four at a time: the loop's own counting a quarter as often
      const std::uint64_t a = classify(x), b = classify(x + 1), c = classify(x + 2), d = classify(x + 3);
      colCount[static_cast<std::size_t>(x)] += a;
      colCount[static_cast<std::size_t>(x + 1)] += b;
      colCount[static_cast<std::size_t>(x + 2)] += c;
      colCount[static_cast<std::size_t>(x + 3)] += d;
      even += a + c;
      odd += b + d;
    };
    int x = 0;
    // Eight sampled pixels are one 64-byte cache line of the row: one prefetch each.
    static_assert(2 * SALIENCY_DENSITY * 8 == 64, "eight sampled pixels a cache line");
    for (; x + 8 <= cols; x += 8) {
      __builtin_prefetch(ahead + 2 * SALIENCY_DENSITY * x);
      alignas(16) std::uint32_t idx[8];
      cellIndices8(p + 2 * SALIENCY_DENSITY * x, idx);
      std::uint64_t w[8];
#pragma GCC unroll 8  // GCC -O2 otherwise keeps it a loop with w[] on the stack
      for (int k = 0; k < 8; ++k) {
        const std::uint8_t c = lut[idx[k]];
        out[(x + k) * MAX_SAL_ROWS] = c;
        w[k] = INC[c];
        colCount[static_cast<std::size_t>(x + k)] += w[k];
      }
      even += (w[0] + w[2]) + (w[4] + w[6]);
      odd += (w[1] + w[3]) + (w[5] + w[7]);
    }
    if (x < cols) __builtin_prefetch(ahead + 2 * SALIENCY_DENSITY * x);
    for (; x + 4 <= cols; x += 4) four(x);
    for (; x < cols; ++x) {
      const std::uint64_t a = classify(x);
      colCount[static_cast<std::size_t>(x)] += a;
      (x & 1 ? odd : even) += a;
    }
    for (int c = 0; c < Background; ++c)
      s.yHist[static_cast<std::size_t>(c)][static_cast<std::size_t>(y)] =
          static_cast<std::uint16_t>((even >> (8 * c) & 0xFF) + (odd >> (8 * c) & 0xFF));
    s.yHist[Background][static_cast<std::size_t>(y)] = 0;
  }
  for (int x = 0; x < cols; ++x) {
    const std::uint64_t w = colCount[static_cast<std::size_t>(x)];
    for (int c = 0; c < Background; ++c)
      s.xHist[static_cast<std::size_t>(c)][static_cast<std::size_t>(x)] = static_cast<std::uint16_t>(w >> (8 * c) & 0xFF);
    s.xHist[Background][static_cast<std::size_t>(x)] = 0;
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
