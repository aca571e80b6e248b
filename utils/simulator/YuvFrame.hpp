// A camera frame as the Nao's cameras deliver it through V4L2 (§3.2 [C]): YUV422 packed as
// YUYV (Y0 U Y1 V per pixel pair), 640x480, stamped with the time it was taken.
// Conversion uses BT.601 full range (Y, U, V all 0..255, U and V centred at 128).
#pragma once

#include <cstdint>
#include <vector>

namespace sim {

struct YuvFrame {
  int width = 0, height = 0;
  std::int64_t timestampUs = 0;     // simulation clock
  std::vector<std::uint8_t> yuyv;   // width * height * 2 bytes, top row first

  // The pixel at column x, row y (0 = top) as Y, U, V.
  void pixel(int x, int y, std::uint8_t& Y, std::uint8_t& U, std::uint8_t& V) const;
};

// rgb: width*height*3 bytes, rows top first. `width` must be even.
void rgbToYuyv(const std::uint8_t* rgb, int width, int height, std::uint8_t* yuyv);
// For tests and PNG dumps: back to RGB (chroma shared by each pixel pair).
std::vector<std::uint8_t> yuyvToRgb(const YuvFrame& frame);

void rgbPixelToYuv(int r, int g, int b, int& Y, int& U, int& V);
void yuvPixelToRgb(int Y, int U, int V, int& r, int& g, int& b);

}  // namespace sim
