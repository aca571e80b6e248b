#include "perception/kinematics/BodyExclusion.hpp"

#include <algorithm>
#include <cmath>

namespace kinematics {

namespace {

// Box points closer to the camera plane than this are clipped: a box reaching behind the
// camera (a shoulder when looking over it) still projects to the part in front.
constexpr float NEAR_MM = 5.0f;

struct P2 {
  float u, v;
};

// The 12 edges of a box whose corners are numbered by bits (x, y, z).
constexpr int EDGES[12][2] = {{0, 1}, {2, 3}, {4, 5}, {6, 7}, {0, 2}, {1, 3},
                              {4, 6}, {5, 7}, {0, 4}, {1, 5}, {2, 6}, {3, 7}};

float cross(const P2& o, const P2& a, const P2& b) {
  return (a.u - o.u) * (b.v - o.v) - (a.v - o.v) * (b.u - o.u);
}

// Lowers bodyRow under the top edge of the convex hull of `pts` (image coordinates).
void rasteriseTop(P2* pts, int n, CameraGeometry& g) {
  if (n == 0) return;
  // Cull boxes wholly below, left or right of the image (most of them, most of the time).
  float minU = pts[0].u, maxU = pts[0].u, minV = pts[0].v;
  for (int i = 1; i < n; ++i) {
    minU = std::min(minU, pts[i].u);
    maxU = std::max(maxU, pts[i].u);
    minV = std::min(minV, pts[i].v);
  }
  if (minV >= static_cast<float>(g.intrinsics.height) - 0.5f || maxU < -0.5f ||
      minU > static_cast<float>(g.intrinsics.width) - 0.5f)
    return;
  std::sort(pts, pts + n, [](const P2& a, const P2& b) { return a.u < b.u || (a.u == b.u && a.v < b.v); });
  // Andrew's monotone chain, the "lower" hull in (u, v): with v growing downwards that is
  // the box's top edge in the image.
  P2 chain[64];
  int k = 0;
  for (int i = 0; i < n; ++i) {
    while (k >= 2 && cross(chain[k - 2], chain[k - 1], pts[i]) <= 0) --k;
    chain[k++] = pts[i];
  }
  const int width = g.intrinsics.width;
  const float height = static_cast<float>(g.intrinsics.height);
  auto lower = [&](int col, float vTop) {
    if (vTop >= height - 0.5f) return;
    const int row = vTop <= 0 ? 0 : static_cast<int>(std::ceil(vTop - 0.5f));
    auto& r = g.bodyRow[static_cast<std::size_t>(col)];
    if (row < r) r = static_cast<std::uint16_t>(row);
  };
  if (k == 1) {  // a single point
    const int col = static_cast<int>(std::lround(chain[0].u));
    if (col >= 0 && col < width) lower(col, chain[0].v);
    return;
  }
  for (int i = 0; i + 1 < k; ++i) {
    const P2 a = chain[i], b = chain[i + 1];
    int c0 = static_cast<int>(std::ceil(a.u - 0.5f)), c1 = static_cast<int>(std::floor(b.u + 0.5f));
    c0 = std::max(c0, 0);
    c1 = std::min(c1, width - 1);
    const float du = b.u - a.u;
    for (int c = c0; c <= c1; ++c) {
      const float t = du > 1e-6f ? std::clamp((static_cast<float>(c) - a.u) / du, 0.0f, 1.0f) : 0.0f;
      lower(c, a.v + t * (b.v - a.v));
    }
  }
}

}  // namespace

void projectBody(const BodyPose& body, const Eigen::Isometry3d& cameraInTorso, CameraGeometry& g) {
  const Eigen::Isometry3d torsoInCamera = cameraInTorso.inverse();
  for (const BodyBox& box : BODY_BOXES) {
    const Eigen::Isometry3d boxInCamera = torsoInCamera * body.link[box.link];
    Eigen::Vector3d c[8];
    bool anyInFront = false;
    for (int i = 0; i < 8; ++i) {
      const Eigen::Vector3d local((i & 1) ? box.max[0] : box.min[0], (i & 2) ? box.max[1] : box.min[1],
                                  (i & 4) ? box.max[2] : box.min[2]);
      c[i] = boxInCamera * local;
      anyInFront |= c[i].x() > NEAR_MM;
    }
    if (!anyInFront) continue;
    // The projection of the box clipped to x >= NEAR is the hull of the projected corners in
    // front and of the points where edges cross the near plane.
    P2 pts[32];
    int n = 0;
    auto project = [&](const Eigen::Vector3d& p) {
      pts[n++] = {g.cx - g.focalPx * static_cast<float>(p.y() / p.x()),
                  g.cy - g.focalPx * static_cast<float>(p.z() / p.x())};
    };
    for (int i = 0; i < 8; ++i)
      if (c[i].x() >= NEAR_MM) project(c[i]);
    for (const auto& e : EDGES) {
      const Eigen::Vector3d &a = c[e[0]], &b = c[e[1]];
      if ((a.x() < NEAR_MM) != (b.x() < NEAR_MM)) {
        const double t = (NEAR_MM - a.x()) / (b.x() - a.x());
        project(a + t * (b - a));
      }
    }
    rasteriseTop(pts, n, g);
  }
}

}  // namespace kinematics
