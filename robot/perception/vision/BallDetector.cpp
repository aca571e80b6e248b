#include "perception/vision/BallDetector.hpp"

#include <algorithm>
#include <cmath>

#include "utils/XorShift32.hpp"

namespace vision {

namespace {

constexpr int D = SALIENCY_DENSITY;

using Rng = rsrandom::XorShift32;  // deterministic: the same frame, the same circle

bool stopColour(Colour c) { return c == Green || c == White; }

// §4.14.2: drop the value farthest from the median `trims` times, return the median of the
// rest. `a` is sorted in place.
float trimmedMedian(float* a, int n, int trims) {
  std::sort(a, a + n);
  int lo = 0, hi = n - 1;
  for (int t = 0; t < trims && hi - lo >= 2; ++t) {
    const float med = a[(lo + hi) / 2];
    if (med - a[lo] > a[hi] - med) ++lo;
    else --hi;
  }
  const int m = hi - lo + 1;
  return m % 2 ? a[lo + m / 2] : 0.5f * (a[lo + m / 2 - 1] + a[lo + m / 2]);
}

}  // namespace

void BallDetector::addPoint(int u, int v) {
  if (dbg_.numPoints >= BallDebug::MAX_EDGE_POINTS) return;
  dbg_.u[static_cast<std::size_t>(dbg_.numPoints)] = static_cast<std::int16_t>(u);
  dbg_.v[static_cast<std::size_t>(dbg_.numPoints)] = static_cast<std::int16_t>(v);
  ++dbg_.numPoints;
}

// §4.14.1: from inside the ball outwards until a V-channel edge (|V(p+1) - V(p-1)| above the
// threshold, then on to where that difference peaks) or a green or white pixel. -1 when the
// scan leaves the image (a cut ball has no edge there) or starts outside the ball.
int BallDetector::scanVertical(const FullRes& img, int u, int v0, int dir, const VisionParams& p) const {
  const int s = img.im.rowStep * dir;
  if (!img.inside(u, v0) || stopColour(img.colour(u, v0))) return -1;
  for (int v = v0 + s; img.inside(u, v + s) && img.inside(u, v - s); v += s) {
    if (stopColour(img.colour(u, v))) {
      // The colour changed: the edge is where V changes most, within a step either side
      // (JPEG blur and the ball's shaded rim classify a pixel or two early, §4.17).
      int best = v - s / 2, bestG = -1;
      for (int k = v - s; k <= v + s; k += s) {
        if (!img.inside(u, k - s) || !img.inside(u, k + s)) continue;
        const int g = std::abs(img.V(u, k + s) - img.V(u, k - s));
        if (g > bestG) bestG = g, best = k;
      }
      return best;
    }
    int g = std::abs(img.V(u, v + s) - img.V(u, v - s));
    if (g > p.ballEdgeV) {
      while (img.inside(u, v + 2 * s)) {
        const int g2 = std::abs(img.V(u, v + 2 * s) - img.V(u, v));
        if (g2 <= g) break;
        g = g2;
        v += s;
      }
      return v;
    }
  }
  return -1;
}

int BallDetector::scanHorizontal(const FullRes& img, int u0, int v, int dir, const VisionParams& p) const {
  // U and V are shared by pixel pairs: difference across two pixels on each side.
  if (!img.inside(u0, v) || stopColour(img.colour(u0, v))) return -1;
  // v is inside: the row is found once, and "u - 2 and u + 2 inside" is u in [2, width - 3]
  // (callgrind: the ball stage 73.5k -> 69k instructions a frame, the same detections).
  const std::uint8_t* row = img.im.row(v);
  const int last = img.im.width - 3;
  for (int u = u0 + dir; u >= 2 && u <= last; u += dir) {
    if (stopColour(img.table.classifyWord(YuvImage::yuyvWordOf(row, u)))) return u;
    int g = std::abs(YuvImage::vOf(row, u + 2) - YuvImage::vOf(row, u - 2));
    if (g > p.ballEdgeV) {
      while (img.inside(u + 3 * dir, v) && img.inside(u - 1 * dir, v)) {
        const int g2 = std::abs(YuvImage::vOf(row, u + dir + 2) - YuvImage::vOf(row, u + dir - 2));
        if (g2 <= g) break;
        g = g2;
        u += dir;
      }
      return u;
    }
  }
  return -1;
}

bool BallDetector::chooseRegion(const Saliency& s, const SaliencyGeometry& geo, const RegionResult& rr,
                                const RobotStage1& robots, const VisionParams& p) {
  int best = -1, bestPixels = 0;
  const int cols = s.cols, rows = s.rows;
  for (int i = 0; i < rr.numRegions; ++i) {
    const Region& g = rr.regions[static_cast<std::size_t>(i)];
    if (g.deleted || g.type != RegionType::Ball || g.totalLength <= bestPixels) continue;
    // §4.14 inside a robot region, unless only in its lower part (a ball at its feet) and the
    // robot does not reach the image bottom.
    bool inRobot = false;
    for (int k = 0; k < robots.num && !inRobot; ++k) {
      const ImageBox& b = robots.robots[static_cast<std::size_t>(k)].sal;
      const bool inside = g.minX >= b.left && g.maxX <= b.right && g.minY >= b.top && g.maxY <= b.bottom;
      const bool lower = g.minY > (b.top + b.bottom) / 2 && b.bottom < rows - 1;
      inRobot = inside && !lower;
    }
    if (inRobot) continue;
    // §4.14 background noise below a misplaced field edge: green above it up to the horizon,
    // or within 10 px in at least two of the other three directions.
    const int mx = (g.minX + g.maxX) / 2;
    bool greenAbove = false;
    for (int y = g.minY - 1; y >= geo.horizon[static_cast<std::size_t>(mx)] && y >= 0 && !greenAbove; --y)
      greenAbove = s.at(mx, y) == Green;
    if (!greenAbove) {
      const int my = (g.minY + g.maxY) / 2;
      int without = 0;
      bool found = false;
      for (int k = 1; k <= p.noiseGreenDistance && !found && g.minX - k >= 0; ++k) found = s.at(g.minX - k, my) == Green;
      without += !found;
      found = false;
      for (int k = 1; k <= p.noiseGreenDistance && !found && g.maxX + k < cols; ++k) found = s.at(g.maxX + k, my) == Green;
      without += !found;
      found = false;
      for (int k = 1; k <= p.noiseGreenDistance && !found && g.maxY + k < rows; ++k) found = s.at(mx, g.maxY + k) == Green;
      without += !found;
      if (without > 1 && g.totalLength < p.noiseMaxPixels) continue;
    }
    best = i;
    bestPixels = g.totalLength;
  }
  dbg_.region = best;
  return best >= 0;
}

void BallDetector::findEdges(const FullRes& img, const RegionResult& rr, const VisionParams& p) {
  const Region& g = rr.regions[static_cast<std::size_t>(dbg_.region)];
  const int step = img.im.rowStep;
  const int left = g.minX * D, right = g.maxX * D + D - 1, top = g.minY * D, bottom = g.maxY * D + D - 1;
  const int midU = (left + right) / 2, midV = ((top + bottom) / 2) / step * step;
  if (g.totalLength < p.fineScanThreshold) {
    // A small ball: every column up and down from the middle row, every row left and right.
    for (int u = left - 2; u <= right + 2; ++u) {
      const int a = scanVertical(img, u, midV, -1, p), b = scanVertical(img, u, midV, +1, p);
      if (a >= 0) addPoint(u, a);
      if (b >= 0) addPoint(u, b);
    }
    for (int v = top / step * step; v <= bottom; v += step) {
      const int a = scanHorizontal(img, midU, v, -1, p), b = scanHorizontal(img, midU, v, +1, p);
      if (a >= 0) addPoint(a, v);
      if (b >= 0) addPoint(b, v);
    }
    return;
  }
  // Larger: start at the region builder's run ends, a few pixels inside, every 4th column
  // (every 8th above LARGE_SCAN_THRESHOLD pixels).
  const bool large = g.totalLength > p.largeScanThreshold;
  int rowTop = top, rowBottom = bottom, k = 0;
  bool rangeSet = false;
  for (int ri = g.firstRun; ri >= 0; ri = rr.runs[static_cast<std::size_t>(ri)].next, ++k) {
    if (large && (k & 1)) continue;
    const Run& run = rr.runs[static_cast<std::size_t>(ri)];
    const int u = run.x * D;
    const int inset = std::min(D, (run.endY - run.startY) * D / 2);
    const int a = scanVertical(img, u, (run.startY * D + inset) / step * step, -1, p);
    const int b = scanVertical(img, u, (run.endY * D - inset) / step * step, +1, p);
    if (a >= 0) addPoint(u, a);
    if (b >= 0) addPoint(u, b);
    // Rows for the side scans: between the ends found next to the region's extremes.
    if ((run.x == g.minX + 1 || run.x == g.maxX - 1) && a >= 0 && b >= 0) {
      if (!rangeSet) rowTop = a, rowBottom = b, rangeSet = true;
      else rowTop = std::min(rowTop, a), rowBottom = std::max(rowBottom, b);
    }
  }
  const int rowStep = (large ? 8 : 4) / step * step;
  for (int v = rowTop / step * step; v <= rowBottom; v += std::max(rowStep, step)) {
    const int a = scanHorizontal(img, midU, v, -1, p), b = scanHorizontal(img, midU, v, +1, p);
    if (a >= 0) addPoint(a, v);
    if (b >= 0) addPoint(b, v);
  }
}

bool BallDetector::fitCircle(float& cu, float& cv, float& r) {
  const int n = dbg_.numPoints;
  if (n < 3) return false;  // [C] MINIMUM_NUM_EDGE_POINTS
  Rng rng{0x2545F491u};
  int m = 0;
  // §4.14.2: 40 circles through three random unique points (perpendicular bisectors).
  for (int t = 0; t < 40 * 4 && m < static_cast<int>(cx_.size()) && m < 40; ++t) {
    const int i = rng.below(n);
    const int j = rng.below(n);
    const int k = rng.below(n);
    if (i == j || j == k || i == k) continue;
    const float x1 = dbg_.u[static_cast<std::size_t>(i)], y1 = dbg_.v[static_cast<std::size_t>(i)];
    const float x2 = dbg_.u[static_cast<std::size_t>(j)], y2 = dbg_.v[static_cast<std::size_t>(j)];
    const float x3 = dbg_.u[static_cast<std::size_t>(k)], y3 = dbg_.v[static_cast<std::size_t>(k)];
    const float det = 2 * ((x2 - x1) * (y3 - y2) - (y2 - y1) * (x3 - x2));
    if (std::abs(det) < 1e-3f) continue;  // collinear
    const float a2 = x2 * x2 + y2 * y2 - x1 * x1 - y1 * y1;
    const float b2 = x3 * x3 + y3 * y3 - x2 * x2 - y2 * y2;
    const float ux = (a2 * (y3 - y2) - b2 * (y2 - y1)) / det;
    const float uy = (b2 * (x2 - x1) - a2 * (x3 - x2)) / det;
    cx_[static_cast<std::size_t>(m)] = ux;
    cy_[static_cast<std::size_t>(m)] = uy;
    cr_[static_cast<std::size_t>(m)] = std::hypot(x1 - ux, y1 - uy);
    ++m;
  }
  if (m < 1) return false;
  const int trims = std::min(15, m - 1);
  cu = trimmedMedian(cx_.data(), m, trims);
  cv = trimmedMedian(cy_.data(), m, trims);
  r = trimmedMedian(cr_.data(), m, trims);
  // A least-squares refinement (Kasa) on the points near that circle: the median of 40
  // samples is robust but coarse; the edge points it agrees with give the centre to a pixel.
  for (int iter = 0; iter < 2; ++iter) {
    double sx = 0, sy = 0, sxx = 0, syy = 0, sxy = 0, sz = 0, sxz = 0, syz = 0;
    int k = 0;
    const float tol = std::max(2.0f, 0.12f * r);
    for (int i = 0; i < n; ++i) {
      const float x = dbg_.u[static_cast<std::size_t>(i)], y = dbg_.v[static_cast<std::size_t>(i)];
      if (std::abs(std::hypot(x - cu, y - cv) - r) > tol) continue;
      const double dx = x - cu, dy = y - cv, z = dx * dx + dy * dy;
      sx += dx, sy += dy, sxx += dx * dx, syy += dy * dy, sxy += dx * dy, sz += z, sxz += dx * z, syz += dy * z;
      ++k;
    }
    if (k < 6) break;
    // Solve [sxx sxy sx; sxy syy sy; sx sy k] [A B C]' = [-sxz -syz -sz]'.
    const double a11 = sxx, a12 = sxy, a13 = sx, a22 = syy, a23 = sy, a33 = k;
    const double b1 = -sxz, b2 = -syz, b3 = -sz;
    const double det = a11 * (a22 * a33 - a23 * a23) - a12 * (a12 * a33 - a23 * a13) + a13 * (a12 * a23 - a22 * a13);
    if (std::abs(det) < 1e-9) break;
    const double A = (b1 * (a22 * a33 - a23 * a23) - a12 * (b2 * a33 - a23 * b3) + a13 * (b2 * a23 - a22 * b3)) / det;
    const double B = (a11 * (b2 * a33 - b3 * a23) - b1 * (a12 * a33 - a23 * a13) + a13 * (a12 * b3 - b2 * a13)) / det;
    const double C = (a11 * (a22 * b3 - a23 * b2) - a12 * (a12 * b3 - b2 * a13) + b1 * (a12 * a23 - a22 * a13)) / det;
    const double ncx = -A / 2, ncy = -B / 2, rr2 = ncx * ncx + ncy * ncy - C;
    if (!(rr2 > 0)) break;
    cu += static_cast<float>(ncx);
    cv += static_cast<float>(ncy);
    r = static_cast<float>(std::sqrt(rr2));
  }
  return std::isfinite(cu) && std::isfinite(cv) && std::isfinite(r);
}

void BallDetector::detect(const FullRes& img, const Saliency& s, const SaliencyGeometry& geo,
                          const FieldEdgeResult& edge, const RegionResult& rr, const RobotStage1& robots,
                          const kinematics::CameraGeometry& g, const VisionParams& p, VisionFrame& out) {
  out.ballSeen = false;
  dbg_.numPoints = 0;
  dbg_.rejected = nullptr;
  if (!chooseRegion(s, geo, rr, robots, p)) return;
  {
    // §4.14.1 scans the full-resolution frame around the region, rows the saliency scan never
    // read: each step down a column is a cache miss, and one after another they cost more than
    // the scans' arithmetic. Ask for the region's rows (a margin round it) all at once.
    const Region& rg = rr.regions[static_cast<std::size_t>(dbg_.region)];
    const int mu = 8, mv = 8;  // camera px: the scans stop at the ball's edge, just outside it
    const int u0 = std::max(0, rg.minX * D - mu), u1 = std::min(img.im.width - 1, rg.maxX * D + D - 1 + mu);
    const int v0 = std::max(0, rg.minY * D - mv), v1 = std::min(img.im.height - 1, rg.maxY * D + D - 1 + mv);
    int budget = 512;  // cache lines: a ball filling the image needs no more to start with
    for (int v = v0; v <= v1 && budget > 0; v += img.im.rowStep)
      for (int b = 2 * u0; b <= 2 * u1 + 63 && budget > 0; b += 64, --budget) __builtin_prefetch(img.im.row(v) + std::min(b, 2 * u1));
  }
  findEdges(img, rr, p);
  float cu = 0, cv = 0, r = 0;
  auto reject = [&](const char* why) { dbg_.rejected = why; };
  if (!fitCircle(cu, cv, r)) return reject("fewer than 3 edge points");
  // §4.14.3 final sanity checks.
  if (r > p.maxBallRadius) return reject("radius too large");
  if (r < p.minBallRadius) return reject("radius too small");
  const int sx = std::clamp(static_cast<int>(cu) / D, 0, s.cols - 1);
  if (cv < static_cast<float>((edge.edgeRow[static_cast<std::size_t>(sx)] - p.edgeMargin) * D) - r * 0.5f)
    return reject("centre above the field edge");
  int minU = 1 << 20, maxU = -1, minV = 1 << 20, maxV = -1;
  for (int i = 0; i < dbg_.numPoints; ++i) {
    minU = std::min<int>(minU, dbg_.u[static_cast<std::size_t>(i)]), maxU = std::max<int>(maxU, dbg_.u[static_cast<std::size_t>(i)]);
    minV = std::min<int>(minV, dbg_.v[static_cast<std::size_t>(i)]), maxV = std::max<int>(maxV, dbg_.v[static_cast<std::size_t>(i)]);
  }
  if (maxU - minU < p.minBallExtent || maxV - minV < p.minBallExtent) return reject("edge extent too small");
  for (int k = 0; k < robots.num; ++k) {
    const RobotCandidate& b = robots.robots[static_cast<std::size_t>(k)];
    if (b.team != Red) continue;
    const float l = static_cast<float>(b.sal.left * D), rt = static_cast<float>(b.sal.right * D + D - 1);
    // A Nao is three to four balls wide at any distance; a "red robot" less than two wide is
    // the ball's own shadowed rim classed red (frame 112: a ball cut by the top border).
    if (rt - l < 4 * r) continue;
    const float t = static_cast<float>(b.sal.top * D), bt = static_cast<float>(b.sal.bottom * D + D - 1);
    if (cu >= l && cu <= rt && cv >= t && cv <= t + 0.75f * (bt - t)) return reject("inside a red robot");
  }
  {  // A robot the robot detector missed: count colours in the ball's box in the saliency image.
    int orange = 0, red = 0;
    const int x0 = std::max(0, static_cast<int>((cu - r) / D)), x1 = std::min(s.cols - 1, static_cast<int>((cu + r) / D));
    const int y0 = std::max(0, static_cast<int>((cv - r) / D)), y1 = std::min(s.rows - 1, static_cast<int>((cv + r) / D));
    for (int x = x0; x <= x1; ++x)
      for (int y = y0; y <= y1; ++y) orange += s.at(x, y) == Orange, red += s.at(x, y) == Red;
    if (red > orange) return reject("more robot red than orange");
    const bool small = r < 10, nearTopOrBottom = cv < static_cast<float>(p.missedRobotEdgeRows) ||
                                                 cv > static_cast<float>(img.im.height - p.missedRobotEdgeRows);
    if (small && nearTopOrBottom && orange < 2 * red) return reject("small, at the top or bottom, reddish");
  }
  {
    const Region& rg = rr.regions[static_cast<std::size_t>(dbg_.region)];
    const float l = static_cast<float>(rg.minX * D), rt = static_cast<float>(rg.maxX * D + D - 1);
    const float t = static_cast<float>(rg.minY * D), bt = static_cast<float>(rg.maxY * D + D - 1);
    if (cu + r < l || cu - r > rt || cv + r < t || cv - r > bt) return reject("circle outside its region");
  }
  // Distance: kinematics to the ball-centre plane; the radius gives a second estimate for the
  // variance (§4.14.3). The report reduces the camera distance to the feet by Pythagoras with
  // the camera height, sqrt(d^2 - dz^2): that is 0 whenever the radius makes the ball nearer
  // the camera than the camera is above it, which a ball a little larger in the image than
  // ballRadiusMm predicts (blur, §4.14.3; or a bigger ball) does in every near frame (46-111
  // of the real frames), and it magnifies a 7% radius error to 40% at the feet. The ball's
  // centre lies on the ray through its centre pixel, so the radius distance is taken along
  // that ray instead: the same figure when the sizes agree, never 0, and a radius error stays
  // the same fraction of the distance.
  BallDetection& b = out.ball;
  b.centreU = cu, b.centreV = cv, b.radiusPx = r, b.edgePoints = dbg_.numPoints;
  {
    const float camDist = p.ballRadiusMm * g.focalPx / r;
    const auto ray = g.pixelToRay(cu, cv);
    const float len = std::sqrt(ray.x * ray.x + ray.y * ray.y + ray.z * ray.z);
    const float x = g.cameraToRobot.t.x + camDist * ray.x / len, y = g.cameraToRobot.t.y + camDist * ray.y / len;
    b.radiusDistanceMm = std::hypot(x, y);
  }
  const auto rrk = g.pixelToRR(cu, cv, p.ballRadiusMm);
  b.rrValid = rrk.has_value();
  if (rrk) {
    if (rrk->distance > b.radiusDistanceMm + p.ballDistanceTolerance) return reject("kinematic distance 2 m beyond the radius distance");
    b.rr = *rrk;
  } else {
    const auto ray = g.pixelToRay(cu, cv);
    b.rr.distance = b.radiusDistanceMm;
    b.rr.heading = std::atan2(ray.y, ray.x);
  }
  const float diff = b.rr.distance - b.radiusDistanceMm;
  const float sd = std::sqrt(diff * diff + 0.0025f * b.rr.distance * b.rr.distance) + 10.0f;
  const float sh = 2.0f / g.focalPx + 0.01f;  // two pixels plus the head's joint error
  b.rr.var = {sd * sd, 0, 0, sh * sh};
  out.ballSeen = true;
}

}  // namespace vision
