#include "PerfectVision.hpp"

#include <algorithm>
#include <cmath>

namespace sim {

double DetectionNoise::detect(double dMm) const {
  const double t = farMm > 0 ? std::clamp(dMm / farMm, 0.0, 1.0) : 1.0;
  return detectNear + (detectFar - detectNear) * t;
}

namespace {

// A world point (mm) in the camera's image: pixel (u, v) if it is in front and inside.
struct Projection {
  bool inImage = false;
  double u = 0, v = 0, depthMm = 0;
};

Projection project(const CameraPose& cam, double xMm, double yMm, double zMm) {
  const Vec3 d = {xMm / 1000 - cam.position[0], yMm / 1000 - cam.position[1], zMm / 1000 - cam.position[2]};
  const Vec3 c = mul(transpose(cam.rotation), d);  // camera axes: right, up, backward
  Projection p;
  p.depthMm = -c[2] * 1000;
  if (p.depthMm <= 1) return p;
  p.u = cam.width / 2.0 + cam.focalPx * c[0] / -c[2];
  p.v = cam.height / 2.0 - cam.focalPx * c[1] / -c[2];
  p.inImage = p.u >= 0 && p.u < cam.width && p.v >= 0 && p.v < cam.height;
  return p;
}

// Robot-relative (Appendix A.2): x forward, y left of the robot's ground point and heading.
struct Relative {
  double x, y;
  double distance() const { return std::hypot(x, y); }
  double heading() const { return std::atan2(y, x); }
};

Relative relative(const ObjectTruth& robot, double xMm, double yMm) {
  const double dx = xMm - robot.x, dy = yMm - robot.y;
  const double c = std::cos(robot.heading), s = std::sin(robot.heading);
  return {c * dx + s * dy, -s * dx + c * dy};
}

}  // namespace

PerfectVision::PerfectVision(const FieldGeometry& field, float ballRadiusMm, PerfectVisionModel model, unsigned seed)
    : field_(field), ballRadiusMm_(ballRadiusMm), model_(model), rng_(seed) {
  const double L = field.length / 2, W = field.width / 2;
  const double boxX = L - field.goalBoxLength, boxY = field.goalBoxWidth / 2;
  const double step = 100;
  auto seg = [&](double ax, double ay, double bx, double by) {
    const double len = std::hypot(bx - ax, by - ay);
    const int n = std::max(1, static_cast<int>(len / step));
    for (int i = 0; i <= n; ++i) linePoints_.push_back({ax + (bx - ax) * i / n, ay + (by - ay) * i / n});
  };
  seg(-L, W, L, W);
  seg(-L, -W, L, -W);
  seg(-L, -W, -L, W);
  seg(L, -W, L, W);
  seg(0, -W, 0, W);
  for (double sx : {-1.0, 1.0}) {
    seg(sx * boxX, -boxY, sx * boxX, boxY);
    seg(sx * boxX, boxY, sx * L, boxY);
    seg(sx * boxX, -boxY, sx * L, -boxY);
  }
  const double r = field.centreCircleDiameter / 2;
  const int n = static_cast<int>(2 * M_PI * r / step);
  for (int i = 0; i < n; ++i) linePoints_.push_back({r * std::cos(2 * M_PI * i / n), r * std::sin(2 * M_PI * i / n)});
  const double ex = L + field.borderLength, ey = W + field.borderWidth;
  edges_ = {{ex, -ey, ex, ey}, {-ex, -ey, -ex, ey}, {-ex, ey, ex, ey}, {-ex, -ey, ex, -ey}};
}

void PerfectVision::detect(const SimWorld& world, int robot, Camera camera, vision::VisionFrame& out) {
  out = vision::VisionFrame{};
  out.camera = camera == Camera::Top ? kinematics::Camera::Top : kinematics::Camera::Bottom;
  out.timestampUs = world.timeUs();
  const CameraPose cam = world.cameraPose(robot, camera);
  const ObjectTruth me = world.robotTruth(robot);
  std::normal_distribution<double> gauss(0, 1);
  std::uniform_real_distribution<double> uniform(0, 1);
  // One detection's noisy robot-relative coordinates, or false if it drops out.
  auto noisy = [&](const DetectionNoise& n, const Relative& rel, RRCoord& rr) {
    const double d = rel.distance();
    if (model_.noise && uniform(rng_) >= n.detect(d)) return false;
    const double sd = n.sd(d);
    rr.distance = static_cast<float>(std::max(0.0, d + (model_.noise ? sd * gauss(rng_) : 0)));
    rr.heading = static_cast<float>(units::normaliseAngle(
        static_cast<float>(rel.heading() + (model_.noise ? n.headingSd * gauss(rng_) : 0))));
    return true;
  };
  // The variances vision reports (its own formulas, so localisation weighs these as rendered ones).
  const float f = static_cast<float>(cam.focalPx);
  auto var = [](RRCoord& rr, float sd, float sh) { rr.var = {sd * sd, 0, 0, sh * sh}; };

  // The ball (§4.14): its centre in the image.
  {
    const ObjectTruth b = world.ballTruth();
    const Projection p = project(cam, b.x, b.y, b.z);
    const Relative rel = relative(me, b.x, b.y);
    if (p.inImage && rel.distance() <= model_.maxBallMm && noisy(model_.ball, rel, out.ball.rr)) {
      out.ballSeen = true;
      out.ball.rrValid = true;
      out.ball.centreU = static_cast<float>(p.u);
      out.ball.centreV = static_cast<float>(p.v);
      out.ball.radiusPx = static_cast<float>(cam.focalPx * ballRadiusMm_ / p.depthMm);
      out.ball.radiusDistanceMm = out.ball.rr.distance;
      out.ball.edgePoints = 8;
      var(out.ball.rr, 0.05f * out.ball.rr.distance + 10.0f, 2.0f / f + 0.01f);  // BallDetector
    }
  }

  // Goal posts (§4.15): the base in the image.
  {
    const double px = field_.goalPostX(), py = field_.goalWidth / 2;
    struct Seen {
      vision::Colour colour;
      double y;  // field y, for the side
      bool positiveX;
      Relative rel;
      Projection base, top;
    };
    std::vector<Seen> seen;
    for (double sx : {1.0, -1.0})
      for (double sy : {1.0, -1.0}) {
        const Projection base = project(cam, sx * px, sy * py, 0);
        if (!base.inImage) continue;
        const bool yellow = (sx > 0) == field_.yellowGoalAtPositiveX;
        seen.push_back({yellow ? vision::Yellow : vision::Blue, sy * py, sx > 0, relative(me, sx * px, sy * py), base,
                        project(cam, sx * px, sy * py, field_.goalPostHeight)});
      }
    std::sort(seen.begin(), seen.end(), [](const Seen& a, const Seen& b) { return a.rel.distance() < b.rel.distance(); });
    if (seen.size() > 2) seen.resize(2);
    for (const Seen& s : seen) {
      bool pair = false;  // both posts of this goal in view: sides known (§4.15.4)
      for (const Seen& o : seen) pair |= &o != &s && o.positiveX == s.positiveX;
      vision::PostDetection post;
      post.colour = s.colour;
      // Facing the goal from the field: the +x goal's left post is at +y, the -x goal's at -y.
      post.side = !pair ? vision::PostSide::Either
                  : ((s.y > 0) == s.positiveX) ? vision::PostSide::Left : vision::PostSide::Right;
      const double halfW = cam.focalPx * field_.goalPostDiameter / 2 / s.base.depthMm;
      post.box = {static_cast<int>(s.base.u - halfW), static_cast<int>(std::max(0.0, s.top.v)),
                  static_cast<int>(s.base.u + halfW), static_cast<int>(s.base.v)};
      post.bottomSeen = true;
      post.topSeen = s.top.inImage;
      if (!noisy(model_.post, s.rel, post.rr)) continue;
      var(post.rr, 0.1f * post.rr.distance + 50.0f, 0.02f);  // GoalDetector, the base seen
      out.posts[static_cast<std::size_t>(out.numPosts++)] = post;
    }
  }

  // Field edges (§4.10): enough of the carpet's end in the image.
  {
    struct Seen {
      int samples;
      Relative a, b;
      Projection pa, pb;
    };
    std::vector<Seen> seen;
    for (const Segment& e : edges_) {
      const double len = std::hypot(e.bx - e.ax, e.by - e.ay);
      const int n = static_cast<int>(len / 100);
      int count = 0;
      Projection first, last;
      double fx = 0, fy = 0, lx = 0, ly = 0;
      for (int i = 0; i <= n; ++i) {
        const double x = e.ax + (e.bx - e.ax) * i / n, y = e.ay + (e.by - e.ay) * i / n;
        const Projection p = project(cam, x, y, 0);
        if (!p.inImage) continue;
        if (count++ == 0) first = p, fx = x, fy = y;
        last = p, lx = x, ly = y;
      }
      if (count >= model_.minEdgeSamples) seen.push_back({count, relative(me, fx, fy), relative(me, lx, ly), first, last});
    }
    std::sort(seen.begin(), seen.end(), [](const Seen& a, const Seen& b) { return a.samples > b.samples; });
    for (const Seen& s : seen) {
      if (out.numEdges >= vision::VisionFrame::MAX_EDGES) break;
      const double dx = s.b.x - s.a.x, dy = s.b.y - s.a.y, len2 = dx * dx + dy * dy;
      if (len2 < 1) continue;
      const double t = -(s.a.x * dx + s.a.y * dy) / len2;
      const Relative foot{s.a.x + t * dx, s.a.y + t * dy};
      vision::FieldEdgeLine e;
      // The image line through the two ends: t1 u + t2 v + t3 = 0, (t1, t2) unit.
      const double du = s.pb.u - s.pa.u, dv = s.pb.v - s.pa.v, l = std::hypot(du, dv);
      if (l > 0) {
        e.t1 = static_cast<float>(-dv / l);
        e.t2 = static_cast<float>(du / l);
        e.t3 = static_cast<float>(-(e.t1 * s.pa.u + e.t2 * s.pa.v));
      }
      e.inliers = s.samples;
      e.groundValid = true;
      if (!noisy(model_.edge, foot, e.rr)) continue;
      var(e.rr, 0.1f * e.rr.distance + 50.0f, 0.05f);  // Vision's edgeToGround
      out.edges[static_cast<std::size_t>(out.numEdges++)] = e;
    }
  }

  // Field-line points (§4.12): every sample in the image, at most 40 spread evenly.
  {
    std::vector<std::pair<Projection, Relative>> in;
    for (const auto& q : linePoints_) {
      const Projection p = project(cam, q[0], q[1], 0);
      if (p.inImage) in.emplace_back(p, relative(me, q[0], q[1]));
    }
    const std::size_t max = vision::VisionFrame::MAX_FIELD_LINE_POINTS;
    const std::size_t skip = (in.size() + max - 1) / max;
    for (std::size_t i = 0; i < in.size() && out.numLinePoints < static_cast<int>(max); i += std::max<std::size_t>(1, skip)) {
      vision::FieldLinePoint pt;
      pt.u = static_cast<float>(in[i].first.u);
      pt.v = static_cast<float>(in[i].first.v);
      if (!noisy(model_.linePoint, in[i].second, pt.rr)) continue;
      const float d = pt.rr.distance;
      var(pt.rr, 0.04f * d + 0.02f * d * d / 1000.0f + 20.0f, 4.0f / f);  // FieldLineDetector
      out.linePoints[static_cast<std::size_t>(out.numLinePoints++)] = pt;
    }
  }

  // Other robots (§4.13): their feet in the image, with their band colour.
  for (int j = 0; j < world.robotCount() && out.numRobots < vision::VisionFrame::MAX_ROBOTS; ++j) {
    if (j == robot) continue;
    const ObjectTruth o = world.robotTruth(j);
    const Projection feet = project(cam, o.x, o.y, 0);
    if (!feet.inImage) continue;
    vision::RobotDetection d;
    d.team = world.team(j) == Team::Red ? vision::Red : vision::Blue;
    const Projection top = project(cam, o.x, o.y, 580);
    const double halfW = cam.focalPx * 150 / std::max(1.0, feet.depthMm);
    d.box = {static_cast<int>(feet.u - halfW), static_cast<int>(std::max(0.0, top.v)), static_cast<int>(feet.u + halfW),
             static_cast<int>(feet.v)};
    d.rrValid = true;
    if (!noisy(model_.robot, relative(me, o.x, o.y), d.rr)) continue;
    var(d.rr, 0.2f * d.rr.distance + 100.0f, units::deg2rad(5));
    out.robots[static_cast<std::size_t>(out.numRobots++)] = d;
  }
}

}  // namespace sim
