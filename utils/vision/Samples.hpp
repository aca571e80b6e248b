// Labelled colour samples for the trainer (§4.8): shapes drawn on recorded frames, in camera
// pixel coordinates (as in vision_yuv2png's PNGs). One per line, '#' starts a comment:
//   <frame name> <colour> rect <u0> <v0> <u1> <v1>       inclusive corners
//   <frame name> <colour> circle <cu> <cv> <radius>
// Every camera pixel inside the shape that the frame stores (a half-height frame stores
// every second row) is one sample.
#pragma once

#include <string>
#include <vector>

#include "perception/vision/Colour.hpp"

namespace vision::tools {

struct SampleShape {
  std::string frame;
  Colour colour = Green;
  bool circle = false;
  int u0 = 0, v0 = 0, u1 = 0, v1 = 0;  // rect corners, or centre (u0, v0) and radius u1
  int line = 0;
};

// Throws std::runtime_error naming the file and line.
std::vector<SampleShape> loadSamples(const std::string& path);

}  // namespace vision::tools
