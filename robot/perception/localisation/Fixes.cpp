#include "perception/localisation/Fixes.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "perception/localisation/PoseFilter.hpp"
#include "types/Coords.hpp"

namespace loc {

namespace {

float sq(float v) { return v * v; }

// The circular mean of two headings.
float meanAngle(float a, float b) { return std::atan2(std::sin(a) + std::sin(b), std::cos(a) + std::cos(b)); }

// Intersections of circles (c0, r0) and (c1, r1); returns how many (0 or 2).
int circleCircle(Eigen::Vector2f c0, float r0, Eigen::Vector2f c1, float r1, Eigen::Vector2f out[2]) {
  const Eigen::Vector2f d = c1 - c0;
  const float D = d.norm();
  if (D < 1e-3f || D > r0 + r1 || D < std::abs(r0 - r1)) return 0;
  const float a = (r0 * r0 - r1 * r1 + D * D) / (2 * D);
  const float h = std::sqrt(std::max(0.0f, r0 * r0 - a * a));
  const Eigen::Vector2f m = c0 + a * d / D, perp(-d.y() / D, d.x() / D);
  out[0] = m + h * perp;
  out[1] = m - h * perp;
  return 2;
}

}  // namespace

float TwoPostCircle::headingAt(const Eigen::Vector2f& p) const {
  const float thL = std::atan2(left.y() - p.y(), left.x() - p.x()) - leftHeading;
  const float thR = std::atan2(right.y() - p.y(), right.x() - p.x()) - rightHeading;
  return units::normaliseAngle(meanAngle(thL, thR));
}

bool twoPostCircle(const FieldModel& field, const PostObs& a, const PostObs& b, TwoPostCircle& out) {
  if (a.colour != b.colour) return false;
  // The left post (facing the goal from the field) is the one further to the robot's left.
  const bool aLeft = a.side == vision::PostSide::Left || (a.side == vision::PostSide::Either && b.side != vision::PostSide::Left &&
                                                          units::normaliseAngle(a.h - b.h) > 0);
  const PostObs& L = aLeft ? a : b;
  const PostObs& R = aLeft ? b : a;
  if (L.side == vision::PostSide::Right || R.side == vision::PostSide::Left) return false;
  const float subtended = units::normaliseAngle(L.h - R.h);
  if (!(subtended > units::deg2rad(1)) || subtended > units::deg2rad(179)) return false;
  const field::Point pl = field.post(a.colour, vision::PostSide::Left), pr = field.post(a.colour, vision::PostSide::Right);
  out.left = {pl.x, pl.y};
  out.right = {pr.x, pr.y};
  out.goalCentre = 0.5f * (out.left + out.right);
  const float W = (out.right - out.left).norm();
  out.into = {field.intoField(a.colour), 0};
  // 2 r sin(theta) = goal width; the centre lies on the goal's axis, on the field side when the
  // angle is acute (inscribed angle theorem).
  out.radius = W / (2 * std::sin(subtended));
  const float off = std::sqrt(std::max(0.0f, out.radius * out.radius - W * W / 4));
  out.centre = out.goalCentre + (subtended < units::PI / 2 ? off : -off) * out.into;
  out.leftHeading = L.h;
  out.rightHeading = R.h;
  out.firstIsLeft = aLeft;
  return true;
}

bool twoPostFix(const LocalisationConfig& cfg, const FieldModel& field, const PostObs& a, const PostObs& b,
                PoseFix& out) {
  TwoPostCircle circle;
  if (!twoPostCircle(field, a, b, circle)) return false;
  const PostObs& L = circle.firstIsLeft ? a : b;
  const PostObs& R = circle.firstIsLeft ? b : a;
  const Eigen::Vector2f &PL = circle.left, &PR = circle.right, &G = circle.goalCentre, &n = circle.into,
                        &C = circle.centre;
  const float W = (PR - PL).norm(), r = circle.radius;
  const float meanD = 0.5f * (L.d + R.d);
  // A distance from a post's width cannot place the robot along the goal (below).
  const bool alongKnown = !L.dFromWidth && !R.dFromWidth;
  Eigen::Vector2f q;
  bool found = false;
  if (meanD < cfg.closeRangeMm && alongKnown) {
    // Close: meet the circle around the nearer post; keep the point in bounds on the field side
    // that keeps the nearer post nearer.
    const bool leftNearer = L.d < R.d;
    const Eigen::Vector2f Pn = leftNearer ? PL : PR, Pf = leftNearer ? PR : PL;
    Eigen::Vector2f pts[2];
    const int k = circleCircle(C, r, Pn, std::min(L.d, R.d), pts);
    float best = std::numeric_limits<float>::max();
    for (int i = 0; i < k; ++i) {
      const Eigen::Vector2f& p = pts[i];
      if (!field.inPlay(p.x(), p.y()) || (p - G).dot(n) <= 0) continue;
      if ((p - Pn).norm() > (p - Pf).norm()) continue;
      const float miss = std::abs((p - Pf).norm() - std::max(L.d, R.d));
      if (miss < best) best = miss, q = p, found = true;
    }
  }
  if (!found) {
    // Mid and far: the direction from the goal centre the two distances give (a along the goal
    // from left to right, b into the field), then along it to the circle.
    // Without a trustworthy difference the far point of the circle: its depth is within a^2 / 2r
    // of the truth's a sideways.
    const Eigen::Vector2f e = (PR - PL) / W;
    const float along = alongKnown ? (sq(L.d) - sq(R.d)) / (2 * W) : 0.0f;
    const float into = std::sqrt(std::max(sq(100.0f), sq(L.d) - sq(along + W / 2)));
    Eigen::Vector2f v = along * e + into * n;
    v.normalize();
    // |G + t v - C| = r, t > 0.
    const Eigen::Vector2f gc = G - C;
    const float B = gc.dot(v), disc = B * B - (gc.squaredNorm() - r * r);
    if (disc < 0) return false;
    const float t = -B + std::sqrt(disc);
    if (!(t > 0)) return false;
    q = G + t * v;
    if (!field.inPlay(q.x(), q.y())) return false;
  }
  out.pose = {q.x(), q.y(), circle.headingAt(q)};
  const float sd = cfg.globalSdMm + cfg.globalSdFrac * meanD;
  out.var = {sq(sd), sq(sd), sq(units::deg2rad(cfg.globalSdDeg))};
  out.axes = AX_ALL;
  // Far: the width-wise position is not to be trusted (§5.3.2.1).
  if (meanD >= cfg.farRangeMm) out.axes = AX_X | AX_T;
  // A distance from a post's width (its base hidden, by a robot in front of it or the image's
  // bottom) is a pixel-quantised, blur-widened guess: the difference of the two distances then
  // says nothing of the width-wise position, and the heading, taken from a point on the circle,
  // inherits that error. The depth is still good: the circle's far side is flat, so only x is
  // fixed. (A robot 2 m in front of the goal, loc_two.scn, made a 16 px post 4390 mm against a
  // true 4100 and put the robot 1.5 m sideways.)
  if (!alongKnown) out.axes = AX_X;
  return true;
}

int postEdgeHypotheses(const LocalisationConfig& cfg, const FieldModel& field, const PostObs& post,
                       const EdgeObs& edge, const EdgeObs* extraEdge, std::array<PoseFix, 8>& out) {
  std::array<field::Point, 2> cands;
  const int nc = field.candidates(post.colour, post.side, cands);
  int n = 0;
  for (int c = 0; c < nc; ++c) {
    for (const EdgeLine& line : field.edges()) {
      // The edge fixes the heading, the post then the position.
      const float theta = units::normaliseAngle(line.normal - edge.phi);
      const float bearing = theta + post.h;
      const float x = cands[static_cast<std::size_t>(c)].x - post.d * std::cos(bearing);
      const float y = cands[static_cast<std::size_t>(c)].y - post.d * std::sin(bearing);
      if (!field.inPlay(x, y)) continue;
      const float tol = 300 + 0.3f * edge.d;
      if (std::abs(line.distance(x, y) - edge.d) > tol) continue;
      if (extraEdge) {
        const int k = matchEdge(field, theta, *extraEdge);
        if (k < 0) continue;
        const EdgeLine& other = field.edges()[static_cast<std::size_t>(k)];
        if (&other == &line || std::abs(other.distance(x, y) - extraEdge->d) > 300 + 0.3f * extraEdge->d) continue;
      }
      PoseFix& f = out[static_cast<std::size_t>(n++)];
      f.pose = {x, y, theta};
      const float sd = cfg.globalSdMm + cfg.globalSdFrac * post.d;
      f.var = {sq(sd), sq(sd), edge.varH};
      f.axes = AX_ALL;
    }
  }
  return n;
}

int matchEdge(const FieldModel& field, float theta, const EdgeObs& e) {
  int best = -1;
  float bestErr = units::deg2rad(45);
  for (int i = 0; i < 4; ++i) {
    const float expected = field.edges()[static_cast<std::size_t>(i)].normal - theta;
    const float err = std::abs(units::normaliseAngle(e.phi - expected));
    if (err < bestErr) bestErr = err, best = i;
  }
  return best;
}

PoseFix edgeFix(const EdgeLine& line, const EdgeObs& e, const Eigen::Vector3f& estimate) {
  PoseFix f;
  f.pose = estimate;
  f.pose[2] = units::normaliseAngle(line.normal - e.phi);
  // The robot is e.d inside the line along the normal: n . p = c - d.
  if (line.goalLine) {
    f.pose[0] = (line.c - e.d) * line.nx;
    f.axes = AX_X | AX_T;
  } else {
    f.pose[1] = (line.c - e.d) * line.ny;
    f.axes = AX_Y | AX_T;
  }
  f.var = {e.varD, e.varD, e.varH};
  return f;
}

bool singlePostFix(const LocalisationConfig& cfg, const FieldModel& field, const PostObs& p,
                   const Eigen::Vector3f& est, PoseFix& out) {
  std::array<field::Point, 2> cands;
  const int nc = field.candidates(p.colour, p.side, cands);
  float best = std::numeric_limits<float>::max();
  for (int c = 0; c < nc; ++c) {
    const Eigen::Vector2f P(cands[static_cast<std::size_t>(c)].x, cands[static_cast<std::size_t>(c)].y);
    Eigen::Vector2f dir = est.head<2>() - P;
    const float len = dir.norm();
    dir = len > 1 ? Eigen::Vector2f(dir / len) : Eigen::Vector2f(field.intoField(p.colour), 0);
    const Eigen::Vector2f q = P + p.d * dir;
    const float theta = units::normaliseAngle(std::atan2(P.y() - q.y(), P.x() - q.x()) - p.h);
    const float score = (q - est.head<2>()).norm() + cfg.postAngleWeight * sq(units::normaliseAngle(theta - est[2]));
    if (score < best) {
      best = score;
      out.pose = {q.x(), q.y(), theta};
    }
  }
  if (nc == 0) return false;
  out.var = {p.varD, p.varD, p.varH};
  out.axes = AX_ALL;
  return true;
}

float lineCost(const FieldLineMap& map, const FrameObs& obs, float x, float y, float theta) {
  const float c = std::cos(theta), s = std::sin(theta);
  float sum = 0;
  for (int i = 0; i < obs.numLinePoints; ++i) {
    const LinePointObs& p = obs.linePoints[static_cast<std::size_t>(i)];
    sum += map.sqDistance(x + p.x * c - p.y * s, y + p.x * s + p.y * c);
  }
  return obs.numLinePoints ? sum / static_cast<float>(obs.numLinePoints) : 0;
}

bool fieldLineFix(const LocalisationConfig& cfg, const FieldLineMap& map, const FrameObs& obs,
                  const Eigen::Vector3f& est, PoseFix& out) {
  if (obs.numLinePoints < cfg.lineMinPoints || !est.allFinite()) return false;
  const int n = obs.numLinePoints;
  // Points rotated once per candidate heading; positions then only shift.
  std::array<float, vision::VisionFrame::MAX_FIELD_LINE_POINTS> rx{}, ry{};
  auto costAt = [&](float dx, float dy) {
    float sum = 0;
    for (int i = 0; i < n; ++i)
      sum += map.sqDistance(est[0] + dx + rx[static_cast<std::size_t>(i)], est[1] + dy + ry[static_cast<std::size_t>(i)]);
    // §5.3.1.3 "a small amount of inertia" against sliding along one line.
    return sum / static_cast<float>(n) + cfg.lineInertia * (dx * dx + dy * dy);
  };
  auto rotate = [&](float theta) {
    const float c = std::cos(theta), s = std::sin(theta);
    for (int i = 0; i < n; ++i) {
      const LinePointObs& p = obs.linePoints[static_cast<std::size_t>(i)];
      rx[static_cast<std::size_t>(i)] = p.x * c - p.y * s;
      ry[static_cast<std::size_t>(i)] = p.x * s + p.y * c;
    }
  };
  // Telescoping: ±200 mm in 50 mm and ±5 deg in 2.5 deg, then 3x finer twice around the best.
  float bx = 0, by = 0, bt = 0, best = std::numeric_limits<float>::max();
  float step = 50, tstep = units::deg2rad(2.5f);
  int span = 4, tspan = 2;
  for (int level = 0; level < 3; ++level) {
    const float cx = bx, cy = by, ct = bt;
    for (int it = -tspan; it <= tspan; ++it) {
      const float dt = ct + static_cast<float>(it) * tstep;
      rotate(est[2] + dt);
      for (int ix = -span; ix <= span; ++ix)
        for (int iy = -span; iy <= span; ++iy) {
          const float dx = cx + static_cast<float>(ix) * step, dy = cy + static_cast<float>(iy) * step;
          const float c = costAt(dx, dy);
          if (c < best) best = c, bx = dx, by = dy, bt = dt;
        }
    }
    step /= 3, tstep /= 3;
    span = 2, tspan = 1;
  }
  // No match at all: every point off the lines.
  if (best >= 0.8f * map.clipSq()) return false;
  // Curvature of the mean cost at the best pose: with N points of noise sd_p, the negative log
  // likelihood is N C / (2 sd_p^2), so var_i = 2 sd_p^2 / (N C''_i).
  const float h = 20, ht = units::deg2rad(1);
  rotate(est[2] + bt);
  const float c0 = costAt(bx, by);
  const float cxx = (costAt(bx + h, by) + costAt(bx - h, by) - 2 * c0) / (h * h);
  const float cyy = (costAt(bx, by + h) + costAt(bx, by - h) - 2 * c0) / (h * h);
  rotate(est[2] + bt + ht);
  const float cp = costAt(bx, by);
  rotate(est[2] + bt - ht);
  const float cm = costAt(bx, by);
  const float ctt = (cp + cm - 2 * c0) / (ht * ht);
  const float k = 2 * sq(cfg.linePointSdMm) / static_cast<float>(n);
  const float floorXY = sq(cfg.lineSdFloorMm), floorT = sq(units::deg2rad(1));
  const float maxXY = sq(2000.0f), maxT = sq(units::deg2rad(30));
  out.pose = {est[0] + bx, est[1] + by, units::normaliseAngle(est[2] + bt)};
  out.var = {std::clamp(cxx > 0 ? k / cxx : maxXY, floorXY, maxXY), std::clamp(cyy > 0 ? k / cyy : maxXY, floorXY, maxXY),
             std::clamp(ctt > 0 ? k / ctt : maxT, floorT, maxT)};
  out.axes = AX_ALL;
  return true;
}

}  // namespace loc
