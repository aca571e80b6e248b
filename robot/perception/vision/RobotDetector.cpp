#include "perception/vision/RobotDetector.hpp"

#if defined(__SSE2__) && !defined(RUNSWIFT_VISION_NO_SIMD)
#define RS_ROBOT_SSE2 1
#include <emmintrin.h>
#endif

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>

namespace vision {

namespace {

bool adjacent(const ImageBox& a, const ImageBox& b) {
  return a.left <= b.right + 1 && b.left <= a.right + 1;
}

void unite(ImageBox& a, const ImageBox& b) {
  a.left = std::min(a.left, b.left), a.right = std::max(a.right, b.right);
  a.top = std::min(a.top, b.top), a.bottom = std::max(a.bottom, b.bottom);
}

void uniteColours(RobotCandidate& a, const RobotCandidate& b) {
  if (b.robotColours.right < b.robotColours.left) return;
  if (a.robotColours.right < a.robotColours.left) a.robotColours = b.robotColours;
  else unite(a.robotColours, b.robotColours);
}

}  // namespace

void detectRobotsStage1(const Saliency& s, const FieldEdgeResult& edge, const RegionResult& rr,
                        const VisionParams& p, RobotStage1& out) {
  out.num = 0;
  const int cols = s.cols, rows = s.rows;
  std::array<RobotCandidate, RobotStage1::MAX> removed{};
  int numRemoved = 0;
  for (int k = 0; k < rr.numRobotRegions; ++k) {
    const RobotRegion& b = rr.robots[static_cast<std::size_t>(k)];
    if (b.deleted) continue;
    RobotCandidate c;
    c.sal = {b.minX, b.minY, b.maxX, b.maxY};
    c.robotColours = {b.robotMinX, b.robotMinY, b.robotMaxX, b.robotMaxY};
    c.numRobotPixels = b.count[Red] + b.count[Blue];
    if (c.numRobotPixels) c.team = b.count[Red] >= b.count[Blue] ? Red : Blue;
    int edgeTop = rows;
    for (int x = b.minX; x <= b.maxX; ++x) edgeTop = std::min<int>(edgeTop, edge.edgeRow[static_cast<std::size_t>(x)]);
    // §4.13.1 sanity checks.
    const bool bad = b.minY > edgeTop + 1 || b.numFieldEdgeRuns * 3 < b.width() ||
                     b.width() < p.minRobotWidth || b.count[White] < p.minWhiteInRobot ||
                     (b.minY <= 0 && b.maxY >= rows - 1 && b.width() * 3 < cols && b.minX > 0 &&
                      b.maxX < cols - 1);
    if (bad) {
      if (numRemoved < RobotStage1::MAX) removed[static_cast<std::size_t>(numRemoved++)] = c;
      continue;
    }
    // Too few band pixels in the region: search the rows above it (the band is often above
    // the field edge) for a robot colour, then want more of it in the next two rows.
    if (c.numRobotPixels < p.robotColoursRequiredBelow) {
      c.team = Unclassified;
      for (int y = b.minY - 1, n = 0; y >= 0 && n < p.robotRowsAbove; --y, ++n) {
        int found = -1;
        for (int x = b.minX; x <= b.maxX && found < 0; ++x)
          if (isRobotColour(s.at(x, y))) found = x;
        if (found < 0) continue;
        const Colour first = s.at(found, y);
        int more = 0, lo = found, hi = found;
        for (int yy = y; yy >= std::max(0, y - 2); --yy)
          for (int x = b.minX; x <= b.maxX; ++x)
            if (s.at(x, yy) == first) {
              more += yy != y;
              lo = std::min(lo, x), hi = std::max(hi, x);
            }
        if (more >= p.robotColoursRequiredAbove) {
          c.team = first;
          // The band's whole width in those rows: stage 2 drops robots whose colours sit
          // only in the left or right fifth (a post beside them), and the first column
          // found alone is always the left-most, which dropped every robot whose band was
          // found this way (simulated frames: 2 robots of 3 at 3-4 m).
          c.robotColours = {lo, std::max(0, y - 2), hi, y};
        }
        break;
      }
    }
    // Combine with the previous robot when the colours agree (or one is unknown) and they
    // touch; an unknown colour without a neighbour is dropped.
    if (out.num > 0) {
      RobotCandidate& last = out.robots[static_cast<std::size_t>(out.num - 1)];
      if (adjacent(last.sal, c.sal) && (c.team == Unclassified || c.team == last.team)) {
        unite(last.sal, c.sal);
        uniteColours(last, c);
        last.numRobotPixels += c.numRobotPixels;
        continue;
      }
    }
    if (c.team == Unclassified) continue;
    if (out.num < RobotStage1::MAX) out.robots[static_cast<std::size_t>(out.num++)] = c;
  }
  // The regions removed above may still widen a confirmed robot they touch.
  for (int i = 0; i < numRemoved; ++i)
    for (int k = 0; k < out.num; ++k)
      if (adjacent(out.robots[static_cast<std::size_t>(k)].sal, removed[static_cast<std::size_t>(i)].sal))
        unite(out.robots[static_cast<std::size_t>(k)].sal, removed[static_cast<std::size_t>(i)].sal);
}

namespace {

// Stage 2's blobs: vertical runs of one robot colour in a saliency column, joined with the runs
// of the two columns before that they overlap (union-find; bounded, nothing allocated a frame).
struct ColourRun {
  std::int16_t x, y0, y1;
  Colour c;
  std::int16_t parent;
};
struct Blob {
  int minX, minY, maxX, maxY, count;
  Colour c;
  int group;
  int red, blue;  // pixels of each robot colour (a group's)
};
constexpr int kMaxRuns = 768, kMaxBlobs = 96;

// The first row from y on holding a robot colour (rows if none). Most of a column that has
// some is other colours: with SSE2, 16 rows a step (MAX_SAL_ROWS leaves the reads in the
// saliency image).
int nextRobotColour(const std::uint8_t* col, int y, int rows) {
#ifdef RS_ROBOT_SSE2
  const __m128i blue = _mm_set1_epi8(static_cast<char>(Blue)), red = _mm_set1_epi8(static_cast<char>(Red));
  for (; y + 16 <= rows; y += 16) {
    const __m128i v = _mm_loadu_si128(reinterpret_cast<const __m128i*>(col + y));
    const int m = _mm_movemask_epi8(_mm_or_si128(_mm_cmpeq_epi8(v, blue), _mm_cmpeq_epi8(v, red)));
    if (m) return y + __builtin_ctz(static_cast<unsigned>(m));
  }
  // The last rows as one more block, the bytes past `rows` masked off (the column array is
  // MAX_SAL_ROWS long): row by row they were a third of this search (callgrind).
  if (y < rows && y + 16 <= MAX_SAL_ROWS) {
    const __m128i v = _mm_loadu_si128(reinterpret_cast<const __m128i*>(col + y));
    const unsigned m = static_cast<unsigned>(_mm_movemask_epi8(_mm_or_si128(_mm_cmpeq_epi8(v, blue), _mm_cmpeq_epi8(v, red)))) &
                       ((1u << (rows - y)) - 1);
    return m ? y + __builtin_ctz(m) : rows;
  }
#endif
  while (y < rows && col[y] != Blue && col[y] != Red) ++y;
  return y;
}

int findRoot(std::array<ColourRun, kMaxRuns>& runs, int i) {
  while (runs[static_cast<std::size_t>(i)].parent != i) {
    ColourRun& r = runs[static_cast<std::size_t>(i)];
    r.parent = runs[static_cast<std::size_t>(r.parent)].parent;
    i = r.parent;
  }
  return i;
}

}  // namespace

void detectRobotsStage2(const Saliency& s, const FieldEdgeResult& edge, const VisionFrame& det,
                        const kinematics::CameraGeometry& g, const VisionParams& p, VisionFrame& out) {
  out.numRobots = 0;
  const int cols = s.cols, rows = s.rows, D = SALIENCY_DENSITY;
  std::array<ColourRun, kMaxRuns> runs;
  std::array<int, MAX_SAL_COLS + 1> colStart{};
  // Goal-post columns: a long vertical blue run and a column either side. Their blue is the
  // post, whole or broken by noise into shorter runs (it would join the crossbar and the
  // robots in front of the goal into one blob): not a robot part.
  std::array<bool, MAX_SAL_COLS + 2> postCol{};
  for (int x = 0; x < cols; ++x) {
    if (s.xHist[Blue][static_cast<std::size_t>(x)] < static_cast<unsigned>(p.robotPostMinRows)) continue;
    const std::uint8_t* col = s.column(x);
    for (int y = 0, run = 0; y < rows; ++y) {
      run = col[y] == Blue ? run + 1 : 0;
      if (run >= p.robotPostMinRows) {
        for (int k = std::max(0, x - 1); k <= x + 1; ++k) postCol[static_cast<std::size_t>(k)] = true;
        break;
      }
    }
  }
  int numRuns = 0;
  for (int x = 0; x < cols; ++x) {
    const auto xs = static_cast<std::size_t>(x);
    colStart[xs] = numRuns;
    if (s.xHist[Blue][xs] + s.xHist[Red][xs] == 0) continue;  // most columns: nothing to scan
    const bool post = postCol[xs];
    const int joinFrom = colStart[static_cast<std::size_t>(std::max(0, x - 2))];
    const std::uint8_t* col = s.column(x);
    // The column's histogram says how many robot colours it holds: stop after the last.
    int left = s.xHist[Blue][xs] + s.xHist[Red][xs];
    for (int y = nextRobotColour(col, 0, rows); y < rows && numRuns < kMaxRuns && left > 0;
         y = nextRobotColour(col, y + 1, rows)) {
      const auto c = static_cast<Colour>(col[y]);
      int y1 = y;
      // One pixel of another colour inside a run is JPEG noise at saliency resolution.
      for (;;) {
        if (y1 + 1 < rows && col[y1 + 1] == c) ++y1;
        else if (y1 + 2 < rows && col[y1 + 2] == c) y1 += 2;
        else break;
      }
      for (int k = y; k <= y1; ++k) left -= col[k] == Blue || col[k] == Red;
      if (post && c == Blue) {
        y = y1;
        continue;
      }
      const int me = numRuns++;
      runs[static_cast<std::size_t>(me)] = {static_cast<std::int16_t>(x), static_cast<std::int16_t>(y),
                                            static_cast<std::int16_t>(y1), c, static_cast<std::int16_t>(me)};
      for (int k = joinFrom; k < colStart[xs]; ++k) {
        const ColourRun& q = runs[static_cast<std::size_t>(k)];
        if (q.c != c || q.y0 > y1 + 1 || q.y1 + 1 < y) continue;
        const int a = findRoot(runs, k), b = findRoot(runs, me);
        if (a != b) runs[static_cast<std::size_t>(std::max(a, b))].parent = static_cast<std::int16_t>(std::min(a, b));
      }
      y = y1;
    }
  }
  // Blobs; goal posts (tall and narrow) and crossbars (wide and flat) are not robot parts
  // (§4.13.2: goal blue and robot blue are one class).
  std::array<Blob, kMaxBlobs> blobs;
  std::array<std::int16_t, kMaxRuns> blobOf{};
  int numBlobs = 0;
  for (int i = 0; i < numRuns; ++i) {
    const ColourRun& r = runs[static_cast<std::size_t>(i)];
    const int k = findRoot(runs, i);
    if (k == i) {
      blobOf[static_cast<std::size_t>(i)] = static_cast<std::int16_t>(numBlobs < kMaxBlobs ? numBlobs : -1);
      if (numBlobs < kMaxBlobs) blobs[static_cast<std::size_t>(numBlobs++)] = {r.x, r.y0, r.x, r.y1, 0, r.c, -1, 0, 0};
    } else {
      blobOf[static_cast<std::size_t>(i)] = blobOf[static_cast<std::size_t>(k)];
    }
    const int b = blobOf[static_cast<std::size_t>(i)];
    if (b < 0) continue;
    Blob& o = blobs[static_cast<std::size_t>(b)];
    o.minX = std::min<int>(o.minX, r.x), o.maxX = std::max<int>(o.maxX, r.x);
    o.minY = std::min<int>(o.minY, r.y0), o.maxY = std::max<int>(o.maxY, r.y1);
    o.count += r.y1 - r.y0 + 1;
    (r.c == Red ? o.red : o.blue) += r.y1 - r.y0 + 1;
  }
  int numGroups = 0;
  for (int i = 0; i < numBlobs; ++i) {
    Blob& b = blobs[static_cast<std::size_t>(i)];
    const int w = b.maxX - b.minX + 1, h = b.maxY - b.minY + 1;
    const bool post = h >= p.robotPostMinRows && h >= 3 * w;
    const bool bar = w >= p.robotBarMinCols && w >= 8 * h;  // a waistband is shorter
    b.group = post || bar ? -2 : -1;
  }
  // Groups: the parts of one robot (head, chest, shoulders, feet trim; or a band) lie close.
  // Both robot colours join one group: the 2009 Naos' dark blue trim is partly classed red
  // where it is shaded (joints, hips), and the team is the colour most of the group has once
  // red that is not a band is set aside (below).
  std::array<Blob, kMaxBlobs> groups;
  constexpr Blob kNoBox = {MAX_SAL_COLS, MAX_SAL_ROWS, -1, -1, 0, Unclassified, -1, 0, 0};
  const auto addTo = [](Blob& box, const Blob& o) {
    box.minX = std::min(box.minX, o.minX), box.maxX = std::max(box.maxX, o.maxX);
    box.minY = std::min(box.minY, o.minY), box.maxY = std::max(box.maxY, o.maxY);
    box.count += o.count, box.red += o.red, box.blue += o.blue;
  };
  for (int i = 0; i < numBlobs; ++i) {
    Blob& b = blobs[static_cast<std::size_t>(i)];
    if (b.group != -1) continue;
    b.group = numGroups;
    Blob gr = b;
    // Each colour's own box: the red one to tell a band from scattered red, the blue one to
    // stand for the group when its red is not a band (below).
    Blob redBox = kNoBox, blueBox = kNoBox;
    addTo(b.c == Red ? redBox : blueBox, b);
    for (bool grown = true; grown;) {
      grown = false;
      for (int j = 0; j < numBlobs; ++j) {
        Blob& o = blobs[static_cast<std::size_t>(j)];
        if (o.group != -1) continue;
        if (o.minX > gr.maxX + p.robotGroupGapCols || o.maxX < gr.minX - p.robotGroupGapCols ||
            o.minY > gr.maxY + p.robotGroupGapRows || o.maxY < gr.minY - p.robotGroupGapRows)
          continue;
        o.group = numGroups;
        gr.minX = std::min(gr.minX, o.minX), gr.maxX = std::max(gr.maxX, o.maxX);
        gr.minY = std::min(gr.minY, o.minY), gr.maxY = std::max(gr.maxY, o.maxY);
        gr.count += o.count;
        gr.red += o.red, gr.blue += o.blue;
        addTo(o.c == Red ? redBox : blueBox, o);
        grown = true;
      }
    }
    // §4.8: robot red is the red team's pink band, a solid patch (on the simulated robots at
    // least 47% of its box at saliency resolution). Red pixels scattered over the group
    // (under 35% of the box of its red: on the real frames almost every red group of frames
    // 000-119 is such, none a robot's band) are shade on the dark blue trim, or dark
    // background things beyond the field that the table calls red (the cases, cables and
    // shelves of 027-039, the blinds of 005-015): they say nothing about a robot, and the
    // group stands or falls by its blue.
    if (redBox.count > 0) {
      const int redArea = (redBox.maxX - redBox.minX + 1) * (redBox.maxY - redBox.minY + 1);
      if (redBox.count * 100 < redArea * p.robotBandMinFillPercent) {
        gr = blueBox;
        if (gr.count == 0) continue;
      }
    }
    gr.c = gr.red > gr.blue ? Red : Blue;
    groups[static_cast<std::size_t>(numGroups++)] = gr;
  }
  for (int k = 0; k < numGroups && out.numRobots < VisionFrame::MAX_ROBOTS; ++k) {
    const Blob& gr = groups[static_cast<std::size_t>(k)];
    if (gr.count < p.minRobotColourPixels || (gr.maxY == gr.minY && gr.minY == 0)) continue;
    // Flat: a crossbar in pieces, a coloured strip along the top border.
    const int gw = gr.maxX - gr.minX + 1, gh = gr.maxY - gr.minY + 1;
    if (gw >= p.robotBarMinCols && gw >= 8 * gh) continue;
    // A robot hides the field from its colours up to the field edge (it is taller than the
    // camera, so its head reaches the horizon): colours with green above them are on the
    // field (the ball's reddish rim, the observer's own arm and feet).
    const int cx = (gr.minX + gr.maxX) / 2;
    const int edgeRow = edge.edgeRow[static_cast<std::size_t>(cx)];
    if (gr.minY > edgeRow + 1) {
      int green = 0;
      const std::uint8_t* col = s.column(cx);
      for (int y = edgeRow; y < gr.minY; ++y) green += col[y] == Green;
      if (green * 10 > (gr.minY - edgeRow) * p.robotMaxGreenAboveTenths) continue;
    }
    // The feet: the first two greens under the colours on or below the field edge (above it
    // green is background, or the robot's own shaded shell, which the table calls green), the
    // median over the group's columns (arms and shoulders end higher, a line under a foot
    // runs on lower).
    std::array<std::int16_t, MAX_SAL_COLS> feetOf{};
    int nFeet = 0;
    for (int x = gr.minX; x <= gr.maxX; ++x) {
      const std::uint8_t* col = s.column(x);
      const int fieldFrom = edge.edgeRow[static_cast<std::size_t>(x)] - p.robotFeetAboveEdgeRows;
      int y = gr.maxY + 1;
      while (y < rows && col[y] != Background &&
             !(y >= fieldFrom && col[y] == Green && (y + 1 >= rows || col[y + 1] == Green)))
        ++y;
      feetOf[static_cast<std::size_t>(nFeet++)] = static_cast<std::int16_t>(y);
    }
    std::nth_element(feetOf.begin(), feetOf.begin() + nFeet / 2, feetOf.begin() + nFeet);
    const int feet = feetOf[static_cast<std::size_t>(nFeet / 2)];
    // The distance the feet give, and a robot's height there.
    const float u = static_cast<float>((gr.minX + gr.maxX + 1) * D) * 0.5f;
    const float vFeet = static_cast<float>(std::min(feet, rows) * D);
    const auto ground = g.pixelToPlane(u, vFeet);
    if (!ground) continue;  // feet above the horizon
    const auto top = g.robotToPixel({ground->x, ground->y, p.robotHeightMm});
    if (!top) continue;
    const float expH = vFeet - top->v;
    if (expH <= 0) continue;
    // From the feet the colours reach at least to a band's height and at most to the head
    // (cut by the top border too: a robot whose feet are this far down would end in view).
    const float span = vFeet - static_cast<float>(gr.minY * D);
    const bool cutAtTop = gr.minY <= 0;
    // Cut by the top border, the robot must reach beyond it: its head would be in view if
    // its feet are less than its height down, and colours at the top row above its head.
    if ((!cutAtTop && span < p.robotMinSpan * expH) || span > p.robotMaxSpan * expH || (cutAtTop && vFeet > expH)) continue;
    // Enough colour for a robot this near: a band (a third of the height wide, a fourteenth
    // tall) covers 2.4% of the height squared; at least a fifth of that (sensed at
    // saliency resolution). Less is a speck of the colour on something else (the red speck
    // above 018's robot, a few shaded pixels on the cases of 021, 027, 034).
    const float expHSal = expH / static_cast<float>(D);
    if (static_cast<float>(gr.count) < p.robotMinColourOfHeightSq * expHSal * expHSal) continue;
    // A few colour pixels scattered over their box, little for the distance: specks on the
    // background beyond the field, not a robot (the wall's fittings at the left border of
    // 014, the clutter along the top border of 042, 043, 116: 5-6 pixels over 16-50 times
    // their number). A far or half-hidden band is as few but solid (a simulated robot's:
    // 4 pixels filling a third of their box).
    const int colourArea = (gr.maxX - gr.minX + 1) * (gr.maxY - gr.minY + 1);
    if (gr.count < p.robotFewColourPixels && static_cast<float>(gr.count) < p.robotFewColourOfHeightSq * expHSal * expHSal &&
        gr.count * 100 < colourArea * p.robotFewFillPercent)
      continue;
    // Not a sliver at the border: cut by the top border, at least a tenth of the robot's
    // height in view (less is its feet alone, indistinguishable from the chroma fringe of
    // a line there: 044, 047, 051); cut by a side border, at least a quarter of its height
    // wide (a narrow strip of colour along the side border is a curtain's or a wall's edge:
    // 031, 059). Simulated robots at the borders keep more than that in view.
    if (cutAtTop && vFeet < p.robotMinInViewAtTop * expH) continue;
    const float widthPx = static_cast<float>((gr.maxX - gr.minX + 1) * D);
    const bool cutAtSide = gr.minX <= 0 || gr.maxX >= cols - 1;
    if (widthPx > p.robotMaxWidth * expH || widthPx < p.robotMinWidth * expH ||
        (cutAtSide && widthPx < p.robotMinWidthAtSide * expH)) continue;
    // Colours spread wider than most of a robot's height yet covering almost none of their
    // box are specks across the background joined into one group, not one robot's trim or
    // band (the blinds and bags left of the goal in 009-015, the shelves of 033-038: where
    // such a group's box centre fell on a robot by the wall it did so by chance).
    if (widthPx > p.robotSparseMaxWidth * expH &&
        gr.count * 100 < (gr.maxX - gr.minX + 1) * (gr.maxY - gr.minY + 1) * p.robotSparseFillPercent)
      continue;
    // What lies between the colours and the feet: a robot's shell is white (grey where
    // shaded, which the table calls green); much black is a case or cables beyond the field
    // whose dark parts the table calls red, much orange is the ball (its reddish rim).
    int black = 0, orange = 0, white = 0, area = 0;
    for (int x = gr.minX; x <= gr.maxX; ++x) {
      const std::uint8_t* col = s.column(x);
      for (int y = gr.minY; y < std::min(feet, rows); ++y)
        black += col[y] == Black, orange += col[y] == Orange, white += col[y] == White;
      area += std::max(0, std::min(feet, rows) - gr.minY);
    }
    // The white body: a Nao's shell is white, so a robot whose colours are in view shows
    // white between them and its feet (on frames 000-119 every robot at least 43%, the
    // simulated ones 35%); colours over green are a dark object at the field edge (the
    // cases and bags of 000, 005, 021, 031). Legs cut by the top border are often shaded,
    // which the table calls green: for them only some white (5%: not a blue patch alone,
    // 115's goal part).
    const int minWhitePercent = gr.minY > 1 ? p.robotMinWhitePercent : p.robotMinWhitePercentCut;
    if (white * 100 < area * minWhitePercent) continue;
    if (black * 100 > area * p.robotMaxBlackPercent || orange * 100 > area * p.robotMaxOrangePercent) continue;
    const ImageBox colours = {gr.minX * D, gr.minY * D, gr.maxX * D + D - 1, gr.maxY * D + D - 1};
    bool drop = false;
    // §4.13.2: blue inside a goal post is the post.
    for (int i = 0; i < det.numPosts && gr.c == Blue; ++i) {
      const ImageBox& pb = det.posts[static_cast<std::size_t>(i)].box;
      drop |= colours.left >= pb.left - 4 && colours.right <= pb.right + 4 && colours.top >= pb.top - 4 &&
              colours.bottom <= pb.bottom + 4;
    }
    // §4.13.2: colours inside the ball: an orange ball with reddish pixels.
    if (det.ballSeen) {
      const float r = det.ball.radiusPx;
      drop |= static_cast<float>(colours.left) >= det.ball.centreU - r &&
              static_cast<float>(colours.right) <= det.ball.centreU + r &&
              static_cast<float>(colours.top) >= det.ball.centreV - r &&
              static_cast<float>(colours.bottom) <= det.ball.centreV + r;
    }
    if (drop) continue;
    const int halfW = std::max((colours.right - colours.left + 1) / 2, static_cast<int>(0.35f * expH));
    const int mid = (colours.left + colours.right) / 2;
    ImageBox box = {std::max(0, mid - halfW), std::max(0, std::min(colours.top, static_cast<int>(vFeet - expH))),
                    std::min(cols * D - 1, mid + halfW), std::min(rows * D - 1, static_cast<int>(vFeet) + D - 1)};
    // Cut by a side border (colours within 2 columns of it), the robot's middle is at or
    // beyond its colours' middle: what is in view reaches from its colours to the border
    // (widened about the colours' middle, the box would stretch away from the border by half
    // a robot: 035's robot by the wall).
    if (gr.maxX >= cols - 3) box.left = colours.left;
    if (gr.minX <= 2) box.right = colours.right;
    // Two groups of one robot (a band split by an arm): one detection.
    bool merged = false;
    for (int i = 0; i < out.numRobots && !merged; ++i) {
      RobotDetection& o = out.robots[static_cast<std::size_t>(i)];
      const int ou = (o.box.left + o.box.right) / 2;
      if (o.team == gr.c && std::abs(ou - mid) * 2 < std::max(o.box.right - o.box.left, box.right - box.left) &&
          box.top <= o.box.bottom && o.box.top <= box.bottom) {
        unite(o.box, box);
        merged = true;
      }
    }
    if (merged) continue;
    RobotDetection& d = out.robots[static_cast<std::size_t>(out.numRobots++)];
    d.team = gr.c;
    d.box = box;
    d.touchesBottom = feet >= rows;
    const auto rr = g.pixelToRR(u, vFeet);
    d.rrValid = rr.has_value();
    if (rr) {
      d.rr = *rr;
      // Feet cut off by the image bottom: the true base is nearer, so widen the distance.
      const float sd = d.touchesBottom ? 0.5f * rr->distance : 0.15f * rr->distance + 50.0f;
      d.rr.var = {sd * sd, 0, 0, units::deg2rad(5) * units::deg2rad(5)};
    }
  }
}

}  // namespace vision
