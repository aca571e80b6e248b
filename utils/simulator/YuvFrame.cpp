#include "YuvFrame.hpp"

#include <algorithm>

namespace sim {

namespace {
inline std::uint8_t clamp8(int v) { return static_cast<std::uint8_t>(std::clamp(v, 0, 255)); }
}  // namespace

// BT.601 full range in 16.16 fixed point: this runs on every pixel of every frame.
void rgbPixelToYuv(int r, int g, int b, int& Y, int& U, int& V) {
  Y = (19595 * r + 38470 * g + 7471 * b + 32768) >> 16;
  U = ((-11059 * r - 21709 * g + 32768 * b + 32768) >> 16) + 128;
  V = ((32768 * r - 27439 * g - 5329 * b + 32768) >> 16) + 128;
  Y = std::clamp(Y, 0, 255);
  U = std::clamp(U, 0, 255);
  V = std::clamp(V, 0, 255);
}

void yuvPixelToRgb(int Y, int U, int V, int& r, int& g, int& b) {
  const int u = U - 128, v = V - 128;
  r = std::clamp(Y + ((91881 * v + 32768) >> 16), 0, 255);
  g = std::clamp(Y - ((22554 * u + 46802 * v + 32768) >> 16), 0, 255);
  b = std::clamp(Y + ((116130 * u + 32768) >> 16), 0, 255);
}

void rgbToYuyv(const std::uint8_t* rgb, int width, int height, std::uint8_t* yuyv) {
  const int pairs = width / 2 * height;
  for (int i = 0; i < pairs; ++i) {
    const std::uint8_t* p = rgb + 6 * i;
    int y0, u0, v0, y1, u1, v1;
    rgbPixelToYuv(p[0], p[1], p[2], y0, u0, v0);
    rgbPixelToYuv(p[3], p[4], p[5], y1, u1, v1);
    std::uint8_t* o = yuyv + 4 * i;
    o[0] = clamp8(y0);
    o[1] = clamp8((u0 + u1 + 1) / 2);
    o[2] = clamp8(y1);
    o[3] = clamp8((v0 + v1 + 1) / 2);
  }
}

void YuvFrame::pixel(int x, int y, std::uint8_t& Y, std::uint8_t& U, std::uint8_t& V) const {
  const std::size_t pair = (static_cast<std::size_t>(y) * width + x) / 2 * 4;
  Y = yuyv[pair + (x % 2 ? 2 : 0)];
  U = yuyv[pair + 1];
  V = yuyv[pair + 3];
}

std::vector<std::uint8_t> yuyvToRgb(const YuvFrame& f) {
  std::vector<std::uint8_t> rgb(static_cast<std::size_t>(f.width) * f.height * 3);
  for (int y = 0; y < f.height; ++y)
    for (int x = 0; x < f.width; ++x) {
      std::uint8_t Y, U, V;
      f.pixel(x, y, Y, U, V);
      int r, g, b;
      yuvPixelToRgb(Y, U, V, r, g, b);
      std::uint8_t* o = &rgb[(static_cast<std::size_t>(y) * f.width + x) * 3];
      o[0] = static_cast<std::uint8_t>(r);
      o[1] = static_cast<std::uint8_t>(g);
      o[2] = static_cast<std::uint8_t>(b);
    }
  return rgb;
}

}  // namespace sim
