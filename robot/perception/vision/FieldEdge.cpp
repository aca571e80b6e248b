#include "perception/vision/FieldEdge.hpp"

#include <algorithm>
#include <cmath>
#include <bit>
#include <limits>

#include "utils/XorShift32.hpp"

// SSE2 at most, and only where the compiler has it (the Nao's Geode has none): the scalar
// loop below is the portable path, and RUNSWIFT_VISION_NO_SIMD forces it (its own test).
#if defined(__SSE2__) && !defined(RUNSWIFT_VISION_NO_SIMD)
#define RS_FIELD_EDGE_SSE2 1
#include <emmintrin.h>
#endif

namespace vision {

namespace {

// A small deterministic generator: the same frame always gives the same lines.
using Rng = rsrandom::XorShift32;

// The first row in [y, end) of saliency column `col` whose colour is a or b, else end.
// end <= MAX_SAL_ROWS: the column array's length, so whole blocks of 16 stay inside it (bytes
// past `end` are read but masked off).
int firstOf(const std::uint8_t* col, int y, int end, std::uint8_t a, std::uint8_t b) {
#if RS_FIELD_EDGE_SSE2
  const __m128i va = _mm_set1_epi8(static_cast<char>(a)), vb = _mm_set1_epi8(static_cast<char>(b));
  for (; y < end && y + 16 <= MAX_SAL_ROWS; y += 16) {
    const __m128i w = _mm_loadu_si128(reinterpret_cast<const __m128i*>(col + y));
    unsigned m = static_cast<unsigned>(_mm_movemask_epi8(_mm_or_si128(_mm_cmpeq_epi8(w, va), _mm_cmpeq_epi8(w, vb))));
    if (end - y < 16) m &= (1u << (end - y)) - 1;
    if (m) return y + std::countr_zero(m);
  }
#endif
  for (; y < end; ++y)
    if (col[y] == a || col[y] == b) return y;
  return end;
}

// How many rows in [y, end) of a saliency column are not colour c, stopping once more than
// `allow` are found (16 rows at a time where SSE2 is there).
int countOther(const std::uint8_t* col, int y, int end, std::uint8_t c, int allow) {
  int n = 0;
#if RS_FIELD_EDGE_SSE2
  const __m128i vc = _mm_set1_epi8(static_cast<char>(c));
  for (; y + 16 <= end && n <= allow; y += 16) {
    const __m128i w = _mm_loadu_si128(reinterpret_cast<const __m128i*>(col + y));
    n += 16 - std::popcount(static_cast<unsigned>(_mm_movemask_epi8(_mm_cmpeq_epi8(w, vc))));
  }
#endif
  for (; y < end && n <= allow; ++y) n += col[y] != c;
  return n;
}

// Total least squares through the points flagged in `use`: the line through their centroid
// along the principal direction.
bool fitLine(const std::int16_t* xs, const std::int16_t* ys, const bool* use, int n,
             EdgeLineSal& out) {
  double sx = 0, sy = 0;
  int m = 0;
  for (int i = 0; i < n; ++i)
    if (use[i]) sx += xs[i], sy += ys[i], ++m;
  if (m < 2) return false;
  const double mx = sx / m, my = sy / m;
  double sxx = 0, syy = 0, sxy = 0;
  for (int i = 0; i < n; ++i)
    if (use[i]) {
      const double dx = xs[i] - mx, dy = ys[i] - my;
      sxx += dx * dx, syy += dy * dy, sxy += dx * dy;
    }
  // Direction of largest spread; the normal is perpendicular to it.
  const double theta = 0.5 * std::atan2(2 * sxy, sxx - syy);
  double t1 = -std::sin(theta), t2 = std::cos(theta);
  if (t2 < 0) t1 = -t1, t2 = -t2;
  out.t1 = static_cast<float>(t1);
  out.t2 = static_cast<float>(t2);
  out.t3 = static_cast<float>(-(t1 * mx + t2 * my));
  return true;
}

}  // namespace

void detectFieldEdge(const Saliency& s, const SaliencyGeometry& geo, const VisionParams& p,
                     FieldEdgeResult& r) {
  const int cols = s.cols, rows = s.rows;
  std::array<std::int16_t, MAX_SAL_COLS> px{}, py{};
  std::array<bool, MAX_SAL_COLS> greenTop{};
  int n = 0, greenAtTop = 0;
  for (int x = 0; x < cols; ++x) {
    const std::uint8_t* col = s.column(x);
    const int top = geo.horizon[static_cast<std::size_t>(x)];
    // The first `accept` greens in a row from `top` on (before any Background), unless black
    // (the border, §4.10 black-border rule) lies within blackLookahead rows below them: then
    // that green is a neighbouring field and the search goes on below the black. Searched a
    // block at a time (firstOf) instead of pixel by pixel: the stretch above the field is
    // long and its colours change unpredictably (the per-pixel branches were mispredicted):
    // the stage went from 7.7-7.9 to 6.5-6.7 us median (vision_bench, four alternating runs),
    // 88k to 76k instructions a frame (callgrind, detectFieldEdge inclusive). FieldEdgeTest
    // checks it against the per-pixel rule.
    const int accept = std::max(1, p.greenRunToAccept);
    int cand = -1;
    for (int y = top; y < rows;) {
      y = firstOf(col, y, rows, Green, Background);
      if (y >= rows || col[y] == Background) break;
      int j = 1;  // greens from y on
      while (j < accept && y + j < rows && col[y + j] == Green) ++j;
      if (j < accept) {
        if (y + j >= rows || col[y + j] == Background) break;
        y += j + 1;  // a non-green ends the run: search on below it
        continue;
      }
      const int end = std::min(rows, y + accept + p.blackLookahead);
      const int k = firstOf(col, y + accept, end, Black, Background);
      if (k < end && col[k] == Black) {
        y = k + 1;
        continue;
      }
      cand = y;
      break;
    }
    // White (or unclassified) from the top of the view down to a near candidate: a field line
    // crossing the top of the image, with carpet beyond it out of view, e.g. the halfway line
    // 300 mm ahead of a robot in the centre circle looking at its feet. Fitted, those columns
    // made a "field edge" 0.3 m away. A real edge under a white wall at the very top is lost
    // for those frames: no edge is better than a false one. Only with the horizon above the
    // image: below a horizon in view, white over green near it is a far edge under a wall.
    bool lineAtTop = top == 0 && cand > 0 && cand <= p.lineAtTopRows;
    for (int y = top; lineAtTop && y < cand; ++y) lineAtTop = col[y] == White || col[y] == Unclassified;
    r.candidate[static_cast<std::size_t>(x)] = static_cast<std::int16_t>(cand);
    if (cand > top && !lineAtTop) {
      px[static_cast<std::size_t>(n)] = static_cast<std::int16_t>(x);
      py[static_cast<std::size_t>(n)] = static_cast<std::int16_t>(cand);
      ++n;
    } else if (cand >= 0) {
      // Green from the first searched row on: the edge is above this column's view, not at
      // its top. Fitted, such columns make an "edge" along the image's top row whenever the
      // head looks down at the carpet, which localisation read as a field edge 0.4-1.5 m
      // away (the striker's pose jumped metres in the simulator).
      ++greenAtTop;
      greenTop[static_cast<std::size_t>(x)] = true;
    }
  }
  r.numCandidates = n;
  r.numLines = 0;

  // §4.10 RANSAC twice: the second run on what the first line did not explain.
  std::array<bool, MAX_SAL_COLS> alive{}, inl{};
  std::array<float, MAX_SAL_COLS + 8> ax{}, ay{};
  std::fill_n(alive.begin(), n, true);
  Rng rng{0x9e3779b9u};
  // §4.10 the field is the intersection of the half-planes below the lines: two edges of one
  // convex field meet at a corner, and each edge's points lie on the field side of the other.
  // So the second line is sought only among the points on or below the first, and must leave
  // the first line's consensus on or below itself. Otherwise it is noise: green clutter
  // beyond the field above the first line, or the goal line a few rows under the edge
  // (nearly parallel to it), which would cut visible field off, and the balls on it.
  std::array<std::int16_t, MAX_SAL_COLS> firstX{}, firstY{};
  int numFirst = 0;
  auto cutsOff = [&](float t1, float t2, float t3) {
    if (t2 < 0) t1 = -t1, t2 = -t2, t3 = -t3;  // above the line: negative
    int above = 0;
    for (int i = 0; i < numFirst; ++i)
      above += t1 * firstX[static_cast<std::size_t>(i)] + t2 * firstY[static_cast<std::size_t>(i)] + t3 < -p.ransacInlierSal;
    return above * 10 > numFirst;  // more than a tenth: noise near the corner allowed
  };
  for (int line = 0; line < 2; ++line) {
    int nAlive = 0;
    for (int i = 0; i < n; ++i) nAlive += alive[static_cast<std::size_t>(i)];
    if (nAlive < p.ransacMinInliers) break;
    // The alive points as floats, padded to whole blocks of 8 with NaN (never within the
    // threshold): the consensus count below runs without a branch or a conversion per point,
    // in blocks the compiler can vectorise; it was most of this stage's instructions.
    int na = 0;
    for (int i = 0; i < n; ++i)
      if (alive[static_cast<std::size_t>(i)]) {
        ax[static_cast<std::size_t>(na)] = px[static_cast<std::size_t>(i)];
        ay[static_cast<std::size_t>(na)] = py[static_cast<std::size_t>(i)];
        ++na;
      }
    for (; na % 8; ++na) ax[static_cast<std::size_t>(na)] = ay[static_cast<std::size_t>(na)] = std::numeric_limits<float>::quiet_NaN();
    int best = 0;
    float bt1 = 0, bt2 = 0, bt3 = 0;
    for (int it = 0; it < p.ransacIterations; ++it) {
      const int a = rng.below(n);
      const int b = rng.below(n);
      if (a == b || !alive[static_cast<std::size_t>(a)] || !alive[static_cast<std::size_t>(b)]) continue;
      const float dx = static_cast<float>(px[static_cast<std::size_t>(b)] - px[static_cast<std::size_t>(a)]);
      const float dy = static_cast<float>(py[static_cast<std::size_t>(b)] - py[static_cast<std::size_t>(a)]);
      const float len = std::sqrt(dx * dx + dy * dy);
      if (len < 1) continue;
      const float t1 = -dy / len, t2 = dx / len;
      const float t3 = -(t1 * px[static_cast<std::size_t>(a)] + t2 * py[static_cast<std::size_t>(a)]);
      int count = 0;
      const float thr = p.ransacInlierSal;
      for (int i = 0; i < na; i += 8) {
        int block = 0;
        for (int k = 0; k < 8; ++k) {
          const float d = t1 * ax[static_cast<std::size_t>(i + k)] + t2 * ay[static_cast<std::size_t>(i + k)] + t3;
          block += (d <= thr) & (d >= -thr);
        }
        count += block;
        // The rest cannot lift it above the best (a tie does not replace it): stop counting.
        // The same lines, a fraction of the count (callgrind).
        if (count + (na - i - 8) <= best) break;
      }
      if (count <= best) continue;
      if (line == 1 && cutsOff(t1, t2, t3)) continue;
      best = count, bt1 = t1, bt2 = t2, bt3 = t3;
      if (best * 10 >= nAlive * 9) break;  // nearly every point agrees: no better line exists
    }
    if (best < p.ransacMinInliers) break;
    for (int i = 0; i < n; ++i)
      inl[static_cast<std::size_t>(i)] = alive[static_cast<std::size_t>(i)] &&
          std::abs(bt1 * px[static_cast<std::size_t>(i)] + bt2 * py[static_cast<std::size_t>(i)] + bt3) <= p.ransacInlierSal;
    EdgeLineSal l;
    if (!fitLine(px.data(), py.data(), inl.data(), n, l) || std::abs(l.t2) < 0.3f) break;  // steeper than ~73 deg: not a field edge
    l.inliers = best;
    // A column green from its first searched row on says the field reaches above its view;
    // an edge line crossing that column inside the view contradicts it. More such columns
    // than the line's own points: the points are the lower rim of something on the carpet
    // (frame 112: a ball cut by the top border of an all-carpet view, whose lower rim made a
    // "field edge" under which nothing, the ball included, was looked at), not an edge.
    // Only columns green (nine pixels in ten) from their top all the way down to where the
    // line crosses them: a real edge with green clutter beyond the field above it (frames
    // 029-036: the floor behind the field classified green in the top rows, a wall and cases
    // under it) has non-green between that clutter and itself, and must keep its line.
    // Counted only when such columns could outnumber the line's points.
    // Stops as soon as the answer is known (vision_bench: the full count cost 1.1 us a frame).
    int contradicted = 0, left = greenAtTop;
    for (int x = 0; x < cols && contradicted <= best && contradicted + left > best; ++x) {
      if (!greenTop[static_cast<std::size_t>(x)]) continue;
      --left;
      const int top = geo.horizon[static_cast<std::size_t>(x)];
      const int to = std::min(rows, static_cast<int>(l.rowAt(static_cast<float>(x))));
      if (to - top <= p.ransacInlierSal) continue;
      const std::uint8_t* col = s.column(x);
      const int allow = (to - top) / 10;
      contradicted += countOther(col, top, to, Green, allow) <= allow;
    }
    if (contradicted > best) break;
    r.lines[static_cast<std::size_t>(r.numLines++)] = l;
    for (int i = 0; i < n; ++i)
      if (inl[static_cast<std::size_t>(i)]) {
        alive[static_cast<std::size_t>(i)] = false;
        if (line == 0) {
          firstX[static_cast<std::size_t>(numFirst)] = px[static_cast<std::size_t>(i)];
          firstY[static_cast<std::size_t>(numFirst)] = py[static_cast<std::size_t>(i)];
          ++numFirst;
        }
      } else if (line == 0 && l.t1 * px[static_cast<std::size_t>(i)] + l.t2 * py[static_cast<std::size_t>(i)] + l.t3 < -p.ransacInlierSal) {
        alive[static_cast<std::size_t>(i)] = false;  // above the first edge: outside the field
      }
  }

  r.wholeImageIsField = r.numLines == 0 && greenAtTop >= std::min(p.minGreenTopColumns, cols / 2);
  for (int x = 0; x < cols; ++x) {
    int e;
    if (r.numLines > 0) {
      float row = -1e9f;
      for (int k = 0; k < r.numLines; ++k) row = std::max(row, r.lines[static_cast<std::size_t>(k)].rowAt(static_cast<float>(x)));
      e = static_cast<int>(std::ceil(std::clamp(row, -1.0f, static_cast<float>(rows))));
    } else if (r.wholeImageIsField) {
      e = 0;
    } else {
      const int c = r.candidate[static_cast<std::size_t>(x)];
      e = c >= 0 ? c : rows;
    }
    e = std::max(e, static_cast<int>(geo.horizon[static_cast<std::size_t>(x)]));
    r.edgeRow[static_cast<std::size_t>(x)] = static_cast<std::int16_t>(std::clamp(e, 0, rows));
  }
}

}  // namespace vision
