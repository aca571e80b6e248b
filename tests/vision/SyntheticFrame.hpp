// Synthetic YUYV frames for the vision tests: a field with known objects drawn at known
// places, and a colour table trained (through the real kernel) on exactly these colours.
#pragma once

#include <cmath>
#include <cstdint>
#include <memory>
#include <vector>

#include "perception/kinematics/CameraGeometry.hpp"
#include "perception/vision/ColourKernel.hpp"
#include "perception/vision/YuvImage.hpp"

namespace vtest {

struct Yuv {
  int y, u, v;
};
inline constexpr Yuv GREEN{100, 110, 100}, WHITE{200, 128, 128}, ORANGE{140, 80, 190},
    BLUE{90, 170, 90}, RED{90, 120, 200};

struct Frame {
  int width = 640, height = 480;
  std::vector<std::uint8_t> yuyv;
  Frame(int w, int h, Yuv fill) : width(w), height(h), yuyv(static_cast<std::size_t>(w * h * 2)) {
    for (int v = 0; v < h; ++v)
      for (int u = 0; u < w; ++u) set(u, v, fill);
  }
  void set(int u, int v, Yuv c) {
    std::uint8_t* p = yuyv.data() + (v * width + (u & ~1)) * 2;
    p[(u & 1) ? 2 : 0] = static_cast<std::uint8_t>(c.y);
    p[1] = static_cast<std::uint8_t>(c.u);
    p[3] = static_cast<std::uint8_t>(c.v);
  }
  void rect(int u0, int v0, int u1, int v1, Yuv c) {
    for (int v = std::max(0, v0); v <= std::min(height - 1, v1); ++v)
      for (int u = std::max(0, u0); u <= std::min(width - 1, u1); ++u) set(u, v, c);
  }
  // A disc, each pixel painted when its centre lies inside.
  void disc(float cu, float cv, float r, Yuv c) {
    for (int v = 0; v < height; ++v)
      for (int u = 0; u < width; ++u)
        if ((u - cu) * (u - cu) + (v - cv) * (v - cv) <= r * r) set(u, v, c);
  }
  vision::YuvImage image() const {
    vision::YuvImage im;
    im.data = yuyv.data();
    im.width = width;
    im.height = height;
    im.strideBytes = 2 * width;
    return im;
  }
  // The same scene as a half-height frame: every second row (as the B-Human recordings).
  std::vector<std::uint8_t> halfHeight() const {
    std::vector<std::uint8_t> out(static_cast<std::size_t>(width * height));
    for (int r = 0; r < height / 2; ++r)
      std::copy_n(yuyv.data() + 2 * r * width * 2, width * 2, out.data() + r * width * 2);
    return out;
  }
};

inline std::shared_ptr<const vision::ColourTable> table() {
  vision::ColourKernel k(2.0f, 0.5f);
  for (int i = 0; i < 20; ++i) {
    k.addSample(GREEN.y, GREEN.u, GREEN.v, vision::Green);
    k.addSample(WHITE.y, WHITE.u, WHITE.v, vision::White);
    k.addSample(ORANGE.y, ORANGE.u, ORANGE.v, vision::Orange);
    k.addSample(BLUE.y, BLUE.u, BLUE.v, vision::Blue);
    k.addSample(RED.y, RED.u, RED.v, vision::Red);
  }
  return std::make_shared<const vision::ColourTable>(k.compile(0.5f));
}

// A bottom camera 450 mm up, pitched down by `pitchDeg`, looking along +x.
inline kinematics::CameraGeometry geometry(float pitchDeg, int width = 640, int height = 480) {
  const float p = pitchDeg * 3.14159265f / 180.0f;
  kinematics::RigidTransform t;
  t.R = {{{std::cos(p), 0, std::sin(p)}, {0, 1, 0}, {-std::sin(p), 0, std::cos(p)}}};
  t.t = {50, 0, 450};
  kinematics::CameraIntrinsics in;
  in.width = width;
  in.height = height;
  kinematics::CameraGeometry g;
  kinematics::setCameraPose(g, kinematics::Camera::Bottom, in, t);
  return g;
}

}  // namespace vtest
