// Full-resolution pixel access for the detectors that refine what the saliency scan found
// (§4.14.1, §4.15.2): colour through the same table, and the channel differences their edge
// tests use. Inline and allocation-free.
#pragma once

#include <cstdlib>

#include "perception/vision/ColourTable.hpp"
#include "perception/vision/YuvImage.hpp"

namespace vision {

struct FullRes {
  const YuvImage& im;
  const ColourTable& table;

  bool inside(int u, int v) const { return u >= 0 && v >= 0 && u < im.width && v < im.height; }
  Colour colour(int u, int v) const { return table.classifyWord(im.yuyvWord(u, v)); }
  int V(int u, int v) const { return im.v(u, v); }
  // §4.15.2 |dY| + |dU| + |dV| between two pixels.
  int yuvDiff(int u0, int v0, int u1, int v1) const {
    return std::abs(im.y(u0, v0) - im.y(u1, v1)) + std::abs(im.u(u0, v0) - im.u(u1, v1)) +
           std::abs(im.v(u0, v0) - im.v(u1, v1));
  }
};

}  // namespace vision
