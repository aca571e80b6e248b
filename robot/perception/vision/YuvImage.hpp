// One YUV422 (YUYV) camera frame as vision sees it: a view, never a copy.
//
// Vision works in camera pixel coordinates (640x480 on the Nao V3, §1.3.2), whatever the frame
// stores. A frame may hold only every `rowStep`-th camera row (the real B-Human frames hold
// every second row: 640x240), so camera row v lives in stored row v / rowStep. Scans that run
// down a column at "full resolution" step `rowStep` camera rows at a time.
#pragma once

#include <cstdint>

#include "perception/kinematics/CameraIntrinsics.hpp"

namespace vision {

struct YuvImage {
  const std::uint8_t* data = nullptr;  // YUYV: bytes 4k..4k+3 of a row are Y0 U Y1 V
  int width = 0;                       // camera columns (even)
  int height = 0;                      // camera rows (storedRows * rowStep)
  int strideBytes = 0;                 // bytes between stored rows (>= 2 * width)
  int rowStep = 1;                     // camera rows per stored row: 1 or 2
  std::int64_t timestampUs = 0;
  kinematics::Camera camera = kinematics::Camera::Bottom;

  int storedRows() const { return height / rowStep; }
  // v / rowStep as a shift (rowStep is 1 or 2, valid(); v >= 0 inside the image): the ball and
  // goal scans (§4.14.1, §4.15.2) call this for every pixel they step over, and the division
  // was an idiv each time.
  const std::uint8_t* row(int v) const { return data + (v >> (rowStep >> 1)) * strideBytes; }
  // Y of pixel (u, v); U and V are shared by the even/odd pixel pair.
  std::uint8_t y(int u, int v) const { return row(v)[2 * u]; }
  std::uint8_t u(int u, int v) const { return row(v)[((u & ~1) << 1) + 1]; }
  std::uint8_t v(int u, int v) const { return row(v)[((u & ~1) << 1) + 3]; }
  // The four bytes Y U Y V of the pair holding pixel u, with u's own Y in the low byte.
  std::uint32_t yuyvWord(int u, int v) const { return yuyvWordOf(row(v), u); }
  // The same from a row already found (a scan along one row finds it once).
  static std::uint32_t yuyvWordOf(const std::uint8_t* row, int u) {
    const std::uint8_t* p = row + ((u & ~1) << 1);
    const std::uint32_t y0 = p[u & 1 ? 2 : 0];
    return y0 | static_cast<std::uint32_t>(p[1]) << 8 | static_cast<std::uint32_t>(p[3]) << 24;
  }
  static std::uint8_t vOf(const std::uint8_t* row, int u) { return row[((u & ~1) << 1) + 3]; }
  bool valid() const {
    return data && width > 0 && width % 2 == 0 && (rowStep == 1 || rowStep == 2) &&
           height > 0 && height % rowStep == 0 && strideBytes >= 2 * width;
  }
};

}  // namespace vision
