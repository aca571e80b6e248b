#include "Overlay.hpp"

#include <algorithm>
#include <cmath>

#include "types/FieldGeometry.hpp"

namespace offnao::tool {

namespace {
std::uint32_t colourRgb(vision::Colour c) {
  switch (c) {
    case vision::Yellow: return 0xFFFF00;
    case vision::Blue: return 0x0040FF;
    case vision::Red: return 0xFF2020;
    default: return 0xFFFFFF;
  }
}
Shape box(const vision::ImageBox& b, std::uint32_t rgb, Layer l) {
  Shape s;
  s.kind = Shape::Box;
  s.x1 = static_cast<float>(b.left);
  s.y1 = static_cast<float>(b.top);
  s.x2 = static_cast<float>(b.right);
  s.y2 = static_cast<float>(b.bottom);
  s.rgb = rgb;
  s.layer = l;
  return s;
}
}  // namespace

bool clipLine(float a, float b, float c, int width, int height, Shape& out) {
  // Intersections with the four borders, kept if on the image's edge.
  const float W = static_cast<float>(width - 1), H = static_cast<float>(height - 1);
  std::vector<std::pair<float, float>> pts;
  if (std::fabs(b) > 1e-6f) {
    for (float u : {0.0f, W}) {
      const float v = -(a * u + c) / b;
      if (v >= 0 && v <= H) pts.emplace_back(u, v);
    }
  }
  if (std::fabs(a) > 1e-6f) {
    for (float v : {0.0f, H}) {
      const float u = -(b * v + c) / a;
      if (u >= 0 && u <= W) pts.emplace_back(u, v);
    }
  }
  if (pts.size() < 2) return false;
  // The two points furthest apart (a corner may appear twice).
  std::size_t bi = 0, bj = 1;
  float best = -1;
  for (std::size_t i = 0; i < pts.size(); ++i)
    for (std::size_t j = i + 1; j < pts.size(); ++j) {
      const float d = std::hypot(pts[i].first - pts[j].first, pts[i].second - pts[j].second);
      if (d > best) best = d, bi = i, bj = j;
    }
  out.kind = Shape::Line;
  out.x1 = pts[bi].first;
  out.y1 = pts[bi].second;
  out.x2 = pts[bj].first;
  out.y2 = pts[bj].second;
  return true;
}

std::vector<Shape> detectionShapes(const vision::VisionFrame& v, std::uint32_t layers, int width, int height) {
  std::vector<Shape> out;
  if (layers & kFieldEdges) {
    for (int i = 0; i < std::min(v.numEdges, vision::VisionFrame::MAX_EDGES); ++i) {
      const auto& e = v.edges[static_cast<std::size_t>(i)];
      Shape s;
      if (clipLine(e.t1, e.t2, e.t3, width, height, s)) {
        s.rgb = kEdgeRgb;
        s.layer = kFieldEdges;
        out.push_back(s);
      }
    }
  }
  if (layers & kLinePoints) {
    for (int i = 0; i < std::min(v.numLinePoints, vision::VisionFrame::MAX_FIELD_LINE_POINTS); ++i) {
      const auto& p = v.linePoints[static_cast<std::size_t>(i)];
      Shape s;
      s.kind = Shape::Dot;
      s.x1 = p.u;
      s.y1 = p.v;
      s.rgb = kLinePointRgb;
      s.layer = kLinePoints;
      out.push_back(s);
    }
  }
  if (layers & kPosts)
    for (int i = 0; i < std::min(v.numPosts, vision::VisionFrame::MAX_POSTS); ++i)
      out.push_back(box(v.posts[static_cast<std::size_t>(i)].box, colourRgb(v.posts[static_cast<std::size_t>(i)].colour), kPosts));
  if (layers & kRobots)
    for (int i = 0; i < std::min(v.numRobots, vision::VisionFrame::MAX_ROBOTS); ++i)
      out.push_back(box(v.robots[static_cast<std::size_t>(i)].box, colourRgb(v.robots[static_cast<std::size_t>(i)].team), kRobots));
  if ((layers & kBall) && v.ballSeen) {
    Shape s;
    s.kind = Shape::Circle;
    s.x1 = v.ball.centreU;
    s.y1 = v.ball.centreV;
    s.x2 = v.ball.radiusPx;
    s.rgb = kBallRgb;
    s.layer = kBall;
    out.push_back(s);
  }
  return out;
}

kinematics::CameraGeometry geometryFor(const recording::KinematicsRecord& k, kinematics::Camera c, int width,
                                       int height, const CameraOffsets& o) {
  kinematics::CameraIntrinsics in;
  in.width = width;
  in.height = height;
  kinematics::RigidTransform pose = k.cameraToRobot[c == kinematics::Camera::Top ? 0 : 1];
  // R' = R * Rz(yaw) * Ry(pitch) * Rx(roll), in the camera's axes (x optical, y left, z up):
  // Ry(+pitch) turns the optical axis towards -z (down), Rz(+yaw) towards +y (left).
  using M = std::array<std::array<float, 3>, 3>;
  const auto mul = [](const M& a, const M& b) {
    M r{};
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        for (int m = 0; m < 3; ++m)
          r[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)] +=
              a[static_cast<std::size_t>(i)][static_cast<std::size_t>(m)] * b[static_cast<std::size_t>(m)][static_cast<std::size_t>(j)];
    return r;
  };
  const float cy = std::cos(o.yaw), sy = std::sin(o.yaw), cp = std::cos(o.pitch), sp = std::sin(o.pitch);
  const float cr = std::cos(o.roll), sr = std::sin(o.roll);
  const M rz{{{cy, -sy, 0}, {sy, cy, 0}, {0, 0, 1}}};
  const M ry{{{cp, 0, sp}, {0, 1, 0}, {-sp, 0, cp}}};
  const M rx{{{1, 0, 0}, {0, cr, -sr}, {0, sr, cr}}};
  pose.R = mul(pose.R, mul(rz, mul(ry, rx)));
  kinematics::CameraGeometry g;
  kinematics::setCameraPose(g, c, in, pose);
  return g;
}

namespace {
void addSegment(const kinematics::CameraGeometry& g, const AbsCoord& pose, float x1, float y1, float x2, float y2,
                float step, std::vector<Shape>& out) {
  const float len = std::hypot(x2 - x1, y2 - y1);
  const int n = std::max(1, static_cast<int>(std::ceil(len / step)));
  std::optional<kinematics::Pixel> prev;
  for (int i = 0; i <= n; ++i) {
    const float t = static_cast<float>(i) / static_cast<float>(n);
    const auto rr = kinematics::fieldToRobot(pose, {x1 + t * (x2 - x1), y1 + t * (y2 - y1), 0});
    const auto px = g.robotToPixel(rr);
    if (px && prev && (g.inImage(*px) || g.inImage(*prev))) {
      Shape s;
      s.kind = Shape::Line;
      s.x1 = prev->u;
      s.y1 = prev->v;
      s.x2 = px->u;
      s.y2 = px->v;
      s.rgb = kFieldLineRgb;
      s.layer = kFieldLines;
      out.push_back(s);
    }
    prev = px;
  }
}
}  // namespace

std::vector<Shape> fieldLineShapes(const kinematics::CameraGeometry& g, const AbsCoord& pose, float stepMm) {
  std::vector<Shape> out;
  for (const auto& l : field::lineSegments()) addSegment(g, pose, l.x1, l.y1, l.x2, l.y2, stepMm, out);
  const float r = field::CENTER_CIRCLE_RADIUS;
  const int n = static_cast<int>(std::ceil(2 * 3.14159265f * r / stepMm));
  for (int i = 0; i < n; ++i) {
    const float a0 = 2 * 3.14159265f * static_cast<float>(i) / static_cast<float>(n);
    const float a1 = 2 * 3.14159265f * static_cast<float>(i + 1) / static_cast<float>(n);
    addSegment(g, pose, r * std::cos(a0), r * std::sin(a0), r * std::cos(a1), r * std::sin(a1), stepMm, out);
  }
  return out;
}

std::vector<Shape> horizonShapes(const kinematics::CameraGeometry& g) {
  Shape s;
  if (!g.horizon.exists || !clipLine(g.horizon.a, g.horizon.b, g.horizon.c, g.intrinsics.width, g.intrinsics.height, s))
    return {};
  s.rgb = kHorizonRgb;
  s.layer = kHorizon;
  return {s};
}

std::vector<std::uint8_t> yuyvToRgb(const std::vector<std::uint8_t>& yuyv, int width, int height) {
  const std::size_t n = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
  std::vector<std::uint8_t> rgb(n * 3);
  if (yuyv.size() < n * 2) return rgb;
  const auto clamp = [](int x) { return static_cast<std::uint8_t>(std::clamp(x, 0, 255)); };
  for (std::size_t p = 0; p + 1 < n; p += 2) {
    const int y0 = yuyv[2 * p], u = yuyv[2 * p + 1] - 128, y1 = yuyv[2 * p + 2], v = yuyv[2 * p + 3] - 128;
    for (int k = 0; k < 2; ++k) {
      const int y = k ? y1 : y0;
      std::uint8_t* o = rgb.data() + 3 * (p + static_cast<std::size_t>(k));
      o[0] = clamp(y + ((359 * v) >> 8));
      o[1] = clamp(y - ((88 * u + 183 * v) >> 8));
      o[2] = clamp(y + ((454 * u) >> 8));
    }
  }
  return rgb;
}

nlohmann::json calibrationArgs(const std::array<CameraOffsets, 2>& change) {
  constexpr double kToDeg = 180.0 / 3.14159265358979323846;
  return {{"relative", true},
          {"cameraoffsetXtop", change[0].yaw * kToDeg},
          {"cameraoffsetYtop", change[0].pitch * kToDeg},
          {"cameraoffsetXbottom", change[1].yaw * kToDeg},
          {"cameraoffsetYbottom", change[1].pitch * kToDeg}};
}

}  // namespace offnao::tool
