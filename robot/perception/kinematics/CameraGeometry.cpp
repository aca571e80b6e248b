#include "perception/kinematics/CameraGeometry.hpp"

#include <cmath>
#include <limits>

namespace kinematics {

Point3 RigidTransform::apply(const Point3& p) const {
  return {R[0][0] * p.x + R[0][1] * p.y + R[0][2] * p.z + t.x,
          R[1][0] * p.x + R[1][1] * p.y + R[1][2] * p.z + t.y,
          R[2][0] * p.x + R[2][1] * p.y + R[2][2] * p.z + t.z};
}

Point3 RigidTransform::applyInverse(const Point3& p) const {
  const float x = p.x - t.x, y = p.y - t.y, z = p.z - t.z;
  return {R[0][0] * x + R[1][0] * y + R[2][0] * z, R[0][1] * x + R[1][1] * y + R[2][1] * z,
          R[0][2] * x + R[1][2] * y + R[2][2] * z};
}

float HorizonLine::rowAt(float u) const {
  if (b == 0) return a * u + c > 0 ? -std::numeric_limits<float>::infinity()
                                   : std::numeric_limits<float>::infinity();
  return -(a * u + c) / b;
}

float CameraGeometry::pitchRad() const {
  // The optical axis is R's first column; its z part is the sine of the upward angle.
  return -std::asin(cameraToRobot.R[2][0]);
}

// In the camera frame the ray through (u, v) is (f, cx - u, cy - v): x along the optical
// axis, y left, z up (§4.4: "a vector that passes through the pixel ... and the focal point").
Point3 CameraGeometry::pixelToRay(float u, float v) const {
  const auto& R = cameraToRobot.R;
  const float x = focalPx, y = cx - u, z = cy - v;
  return {R[0][0] * x + R[0][1] * y + R[0][2] * z, R[1][0] * x + R[1][1] * y + R[1][2] * z,
          R[2][0] * x + R[2][1] * y + R[2][2] * z};
}

std::optional<Point3> CameraGeometry::pixelToPlane(float u, float v, float planeZ) const {
  const Point3 d = pixelToRay(u, v);
  const Point3& o = cameraToRobot.t;
  // Reject rays within ~1e-6 rad of parallel: their intersection is at "infinity" (§4.5).
  const float len = std::sqrt(d.x * d.x + d.y * d.y + d.z * d.z);
  if (std::abs(d.z) <= 1e-6f * len) return std::nullopt;
  const float s = (planeZ - o.z) / d.z;
  if (!(s > 0)) return std::nullopt;
  return Point3{o.x + s * d.x, o.y + s * d.y, planeZ};
}

std::optional<RRCoord> CameraGeometry::pixelToRR(float u, float v, float planeZ) const {
  const auto p = pixelToPlane(u, v, planeZ);
  if (!p) return std::nullopt;
  RRCoord rr;
  rr.distance = std::hypot(p->x, p->y);
  rr.heading = std::atan2(p->y, p->x);
  return rr;
}

std::optional<Pixel> CameraGeometry::robotToPixel(const Point3& p) const {
  const Point3 c = cameraToRobot.applyInverse(p);
  if (!(c.x > 1e-3f)) return std::nullopt;  // behind (or in) the camera
  return Pixel{cx - focalPx * c.y / c.x, cy - focalPx * c.z / c.x};
}

bool CameraGeometry::inImage(const Pixel& p) const {
  return p.u > -0.5f && p.v > -0.5f && p.u < static_cast<float>(intrinsics.width) - 0.5f &&
         p.v < static_cast<float>(intrinsics.height) - 0.5f;
}

bool CameraGeometry::isBody(int u, int v) const {
  if (u < 0 || u >= intrinsics.width) return false;
  return v >= static_cast<int>(bodyRow[static_cast<std::size_t>(u)]);
}

Point3 fieldToRobot(const AbsCoord& robot, const Point3& f) {
  const float c = std::cos(robot.theta), s = std::sin(robot.theta);
  const float dx = f.x - robot.x, dy = f.y - robot.y;
  return {c * dx + s * dy, -s * dx + c * dy, f.z};
}

Point3 robotToField(const AbsCoord& robot, const Point3& r) {
  const float c = std::cos(robot.theta), s = std::sin(robot.theta);
  return {robot.x + c * r.x - s * r.y, robot.y + s * r.x + c * r.y, r.z};
}

void setCameraPose(CameraGeometry& g, Camera camera, const CameraIntrinsics& in,
                   const RigidTransform& pose) {
  g.camera = camera;
  g.intrinsics = in;
  g.focalPx = in.focalPx();
  g.cx = in.cx();
  g.cy = in.cy();
  g.cameraToRobot = pose;
  // §4.5 the horizon: the pixels whose rays are level, i.e. the ray's z part
  // R20 f + R21 (cx - u) + R22 (cy - v) is zero. This is the image of every point at infinity
  // on the ground plane, the same line the report gets by projecting two such points.
  const auto& R = pose.R;
  HorizonLine& h = g.horizon;
  h.a = -R[2][1];
  h.b = -R[2][2];
  h.c = R[2][0] * g.focalPx + R[2][1] * g.cx + R[2][2] * g.cy;
  h.exists = std::hypot(h.a, h.b) > 1e-6f;
  h.leftRow = h.rowAt(0);
  h.rightRow = h.rowAt(static_cast<float>(in.width - 1));
  g.bodyRow.fill(static_cast<std::uint16_t>(in.height));
}

}  // namespace kinematics
