#include "FieldPoseFit.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "types/FieldGeometry.hpp"

namespace bhuman {

using kinematics::CameraGeometry;
using kinematics::Point3;

namespace {

constexpr float PI = 3.14159265f;
constexpr float INLIER_MM = 150;  // residuals are capped here: robots, walls, the ball
constexpr float MARGIN_MM = 1500;

float segmentDistance(float px, float py, const field::LineSegment& s) {
  const float dx = s.x2 - s.x1, dy = s.y2 - s.y1;
  const float len2 = dx * dx + dy * dy;
  float t = len2 > 0 ? ((px - s.x1) * dx + (py - s.y1) * dy) / len2 : 0;
  t = std::clamp(t, 0.0f, 1.0f);
  return std::hypot(px - (s.x1 + t * dx), py - (s.y1 + t * dy));
}

}  // namespace

float FieldLineMap::exactDistance(float x, float y) {
  float d = std::abs(std::hypot(x, y) - field::CENTER_CIRCLE_RADIUS);
  for (const auto& s : field::lineSegments()) d = std::min(d, segmentDistance(x, y, s));
  return d;
}

FieldLineMap::FieldLineMap(float cellMm) : cell_(cellMm) {
  x0_ = -(field::LENGTH / 2 + MARGIN_MM);
  y0_ = -(field::WIDTH / 2 + MARGIN_MM);
  nx_ = static_cast<int>(std::ceil(-2 * x0_ / cell_)) + 1;
  ny_ = static_cast<int>(std::ceil(-2 * y0_ / cell_)) + 1;
  d_.resize(static_cast<std::size_t>(nx_) * static_cast<std::size_t>(ny_));
  for (int j = 0; j < ny_; ++j)
    for (int i = 0; i < nx_; ++i)
      d_[static_cast<std::size_t>(j) * nx_ + i] = exactDistance(x0_ + i * cell_, y0_ + j * cell_);
}

float FieldLineMap::distance(float x, float y) const {
  const int i = static_cast<int>(std::lround((x - x0_) / cell_));
  const int j = static_cast<int>(std::lround((y - y0_) / cell_));
  if (i < 0 || j < 0 || i >= nx_ || j >= ny_) return std::numeric_limits<float>::max();
  return d_[static_cast<std::size_t>(j) * nx_ + i];
}

std::vector<LinePoint> extractLinePoints(const YuyvFrame& f, const CameraGeometry& cam, float maxRange) {
  std::vector<LinePoint> out;
  const int step = static_cast<int>(std::lround(static_cast<float>(cam.intrinsics.height) / f.height));
  auto usable = [&](int u, int v) {  // data pixel
    const float vf = static_cast<float>(v * step);
    return !cam.aboveHorizon(static_cast<float>(u), vf) && !cam.isBody(u, v * step);
  };
  auto add = [&](float u, float v) {
    const float vf = v * static_cast<float>(step);
    const auto p = cam.pixelToPlane(u, vf);
    if (!p) return;
    const float r = std::hypot(p->x, p->y);
    if (r > maxRange) return;
    out.push_back({u, vf, *p, r});
  };
  constexpr int MAX_RUN = 60, GAP = 2;
  // A run of white pixels [a, b] along a scan with green within GAP before and after.
  auto scan = [&](int n, auto white, auto green, auto emit) {
    int i = 0;
    while (i < n) {
      if (!white(i)) {
        ++i;
        continue;
      }
      int b = i;
      while (b + 1 < n && white(b + 1)) ++b;
      bool before = false, after = false;
      for (int k = 1; k <= GAP; ++k) {
        before |= i - k >= 0 && green(i - k);
        after |= b + k < n && green(b + k);
      }
      if (before && after && b - i + 1 <= MAX_RUN) emit(0.5f * static_cast<float>(i + b));
      i = b + 1;
    }
  };
  for (int u = 0; u < f.width; u += 2)
    scan(
        f.height, [&](int v) { return usable(u, v) && f.white(u, v); },
        [&](int v) { return usable(u, v) && f.green(u, v); },
        [&](float v) { add(static_cast<float>(u), v); });
  for (int v = 0; v < f.height; v += 2)
    scan(
        f.width, [&](int u) { return usable(u, v) && f.white(u, v); },
        [&](int u) { return usable(u, v) && f.green(u, v); },
        [&](float u) { add(u, static_cast<float>(v)); });
  return out;
}

namespace {

struct Candidate {
  float x, y, t;
  double cost;
};

double cost(const std::vector<LinePoint>& pts, const FieldLineMap& map, float x, float y, float t,
            std::size_t stride = 1) {
  const float c = std::cos(t), s = std::sin(t);
  double sum = 0;
  for (std::size_t i = 0; i < pts.size(); i += stride) {
    const auto& p = pts[i];
    const float fx = x + c * p.robot.x - s * p.robot.y, fy = y + s * p.robot.x + c * p.robot.y;
    // Far points carry a larger ground error per pixel: weigh residuals by 1 m / range.
    const float w = 1000.0f / std::max(1000.0f, p.rangeMm);
    const float d = std::min(map.distance(fx, fy), INLIER_MM) * w;
    sum += d * d;
  }
  return sum;
}

Candidate refine(const std::vector<LinePoint>& pts, const FieldLineMap& map, Candidate c) {
  c.cost = cost(pts, map, c.x, c.y, c.t);
  float sxy = 60, st = 2 * PI / 180;
  while (sxy > 0.5f) {
    bool improved = false;
    for (const auto& d : {std::array<float, 3>{sxy, 0, 0}, {-sxy, 0, 0}, {0, sxy, 0}, {0, -sxy, 0},
                          {0, 0, st}, {0, 0, -st}}) {
      const double k = cost(pts, map, c.x + d[0], c.y + d[1], c.t + d[2]);
      if (k < c.cost) {
        c = {c.x + d[0], c.y + d[1], c.t + d[2], k};
        improved = true;
      }
    }
    if (!improved) {
      sxy /= 2;
      st /= 2;
    }
  }
  return c;
}

PoseFit summarise(const std::vector<LinePoint>& pts, const Candidate& w) {
  PoseFit fit;
  fit.points = static_cast<int>(pts.size());
  fit.pose.x = w.x;
  fit.pose.y = w.y;
  fit.pose.theta = units::normaliseAngle(w.t);
  fit.robustRmsMm = std::sqrt(w.cost / static_cast<double>(pts.size()));
  const float c = std::cos(w.t), s = std::sin(w.t);
  double sum = 0;
  int inliers = 0;
  for (const auto& p : pts) {
    const float d = FieldLineMap::exactDistance(w.x + c * p.robot.x - s * p.robot.y, w.y + s * p.robot.x + c * p.robot.y);
    if (d < INLIER_MM) {
      sum += d;
      ++inliers;
    }
  }
  fit.meanResidualMm = inliers ? sum / inliers : 0;
  fit.inlierFraction = static_cast<double>(inliers) / static_cast<double>(pts.size());
  return fit;
}

}  // namespace

LineSupport::LineSupport(const YuyvFrame& frame, const CameraGeometry& cam) : frame_(frame), cam_(cam) {
  for (const auto& s : field::lineSegments()) {
    const float len = std::hypot(s.x2 - s.x1, s.y2 - s.y1);
    const int n = std::max(1, static_cast<int>(len / 25));
    for (int i = 0; i <= n; ++i) {
      const float t = static_cast<float>(i) / static_cast<float>(n);
      samples_.push_back({s.x1 + t * (s.x2 - s.x1), s.y1 + t * (s.y2 - s.y1), 0});
    }
  }
  const int n = static_cast<int>(2 * PI * field::CENTER_CIRCLE_RADIUS / 25);
  for (int i = 0; i < n; ++i) {
    const float a = 2 * PI * static_cast<float>(i) / static_cast<float>(n);
    samples_.push_back({field::CENTER_CIRCLE_RADIUS * std::cos(a), field::CENTER_CIRCLE_RADIUS * std::sin(a), 0});
  }
}

double LineSupport::unsupportedFraction(const AbsCoord& pose) const {
  const int step = static_cast<int>(std::lround(static_cast<float>(cam_.intrinsics.height) / frame_.height));
  int seen = 0, missing = 0;
  for (const auto& f : samples_) {
    const kinematics::Point3 rr = kinematics::fieldToRobot(pose, f);
    if (std::hypot(rr.x, rr.y) > 5000) continue;  // too far to trust either way
    const auto p = cam_.robotToPixel(rr);
    if (!p || !cam_.inImage(*p)) continue;
    const int u = static_cast<int>(std::lround(p->u)), v = static_cast<int>(std::lround(p->v / step));
    if (cam_.aboveHorizon(p->u, p->v) || cam_.isBody(u, v * step) || v < 0 || v >= frame_.height) continue;
    ++seen;
    bool white = false;
    for (int d = -2; d <= 2 && !white; ++d) {
      white |= v + d >= 0 && v + d < frame_.height && frame_.white(u, v + d);
      white |= u + d >= 0 && u + d < frame_.width && frame_.white(u + d, v);
    }
    missing += !white;
  }
  return seen ? static_cast<double>(missing) / seen : 0.0;
}

PoseFit fitPose(const std::vector<LinePoint>& pts, const FieldLineMap& map, const LineSupport* support) {
  PoseFit fit;
  fit.points = static_cast<int>(pts.size());
  if (pts.empty()) return fit;
  const std::size_t stride = std::max<std::size_t>(1, pts.size() / 150);
  const std::size_t keep = support ? 200 : 40;
  std::vector<Candidate> best;
  const float X = field::LENGTH / 2 + 300, Y = field::WIDTH / 2 + 300;
  for (float t = -PI / 2; t < PI / 2; t += 3 * PI / 180)
    for (float x = -X; x <= X; x += 100)
      for (float y = -Y; y <= Y; y += 100) {
        const double c = cost(pts, map, x, y, t, stride);
        if (best.size() < keep || c < best.back().cost) {
          best.insert(std::upper_bound(best.begin(), best.end(), c,
                                       [](double v, const Candidate& b) { return v < b.cost; }),
                      {x, y, t, c});
          if (best.size() > keep) best.pop_back();
        }
      }
  // Score: the mean capped squared residual, plus each unseen predicted line sample counted as
  // an outlier at the cap.
  auto score = [&](const Candidate& c, double& unseen) {
    unseen = support ? support->unsupportedFraction({c.x, c.y, c.t, {}}) : 0.0;
    return c.cost / static_cast<double>(pts.size()) + unseen * INLIER_MM * INLIER_MM;
  };
  Candidate winner{0, 0, 0, std::numeric_limits<double>::max()};
  double winnerScore = std::numeric_limits<double>::max(), winnerUnseen = 0;
  for (Candidate c : best) {
    c = refine(pts, map, c);
    double unseen = 0;
    const double sc = score(c, unseen);
    if (sc < winnerScore) {
      winner = c;
      winnerScore = sc;
      winnerUnseen = unseen;
    }
  }
  fit = summarise(pts, winner);
  fit.unsupported = winnerUnseen;
  return fit;
}

PoseFit evaluatePose(const std::vector<LinePoint>& pts, const FieldLineMap& map, const AbsCoord& pose) {
  if (pts.empty()) return PoseFit{};
  return summarise(pts, {pose.x, pose.y, pose.theta, cost(pts, map, pose.x, pose.y, pose.theta)});
}

PoseFit refinePose(const std::vector<LinePoint>& pts, const FieldLineMap& map, const AbsCoord& start) {
  if (pts.empty()) return PoseFit{};
  return summarise(pts, refine(pts, map, {start.x, start.y, start.theta, 0}));
}

}  // namespace bhuman
