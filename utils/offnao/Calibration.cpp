#include "Calibration.hpp"

#include <algorithm>
#include <cmath>

#include "Overlay.hpp"

namespace offnao::tool {

namespace {
vision::YuvImage image(const recording::CameraRecord& f) {
  vision::YuvImage im;
  im.data = f.yuyv.data();
  im.width = f.width;
  im.height = f.height;
  im.strideBytes = 2 * f.width;
  im.rowStep = 1;
  im.timestampUs = f.timestampUs;
  im.camera = f.which;
  return im;
}
}  // namespace

long ColourTraining::addRect(const recording::CameraRecord& f, int u0, int v0, int u1, int v1, vision::Colour c) {
  if (f.yuyv.size() < static_cast<std::size_t>(f.width) * static_cast<std::size_t>(f.height) * 2) return 0;
  const vision::YuvImage im = image(f);
  long n = 0;
  for (int v = std::max(0, std::min(v0, v1)); v <= std::min(im.height - 1, std::max(v0, v1)); ++v)
    for (int u = std::max(0, std::min(u0, u1)); u <= std::min(im.width - 1, std::max(u0, u1)); ++u) {
      kernel_.addSample(im.y(u, v), im.u(u, v), im.v(u, v), c);
      ++n;
    }
  return n;
}

std::vector<CloudPoint> colourCloud(const vision::ColourTable& t, float yawRad, float pitchRad, int stride) {
  std::vector<CloudPoint> out;
  stride = std::max(1, stride);
  const float cy = std::cos(yawRad), sy = std::sin(yawRad), cp = std::cos(pitchRad), sp = std::sin(pitchRad);
  const int n = 1 << vision::ColourTable::BITS;
  for (int y = 0; y < n; y += stride)
    for (int u = 0; u < n; u += stride)
      for (int v = 0; v < n; v += stride) {
        const vision::Colour c = t.classify(y << 2, u << 2, v << 2);
        if (c == vision::Unclassified || c == vision::Background) continue;
        // Centred cube coordinates in -0.5..0.5: U across, V deep, Y up.
        const float X = static_cast<float>(u) / (n - 1) - 0.5f, Y = static_cast<float>(y) / (n - 1) - 0.5f;
        const float Z = static_cast<float>(v) / (n - 1) - 0.5f;
        const float x1 = cy * X + sy * Z, z1 = -sy * X + cy * Z;
        const float y1 = cp * Y - sp * z1;
        // The cube's projection fits in a square of side sqrt(3).
        out.push_back({0.5f + x1 / 1.7320508f, 0.5f + y1 / 1.7320508f, c});
      }
  return out;
}

VisionRerun::VisionRerun(std::shared_ptr<const vision::ColourTable> table) : vision_(std::move(table)) {}

vision::VisionFrame VisionRerun::run(const recording::CameraRecord& f, const recording::KinematicsRecord& k) {
  if (f.yuyv.size() < static_cast<std::size_t>(f.width) * static_cast<std::size_t>(f.height) * 2)
    throw std::invalid_argument("the frame holds fewer pixels than its size says");
  const kinematics::CameraGeometry g = geometryFor(k, f.which, f.width, f.height);
  vision::VisionFrame out;
  vision_.process(image(f), g, out);
  return out;
}

}  // namespace offnao::tool
