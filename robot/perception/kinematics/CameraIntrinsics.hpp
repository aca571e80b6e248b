// The Nao V3's two cameras and their pinhole model. Plain data, no Eigen: vision includes it.
//
// Defaults: 640x480 per camera (§3.2 of the digest), square pixels, principal point at the
// image centre, and the focal length of the 2010 code's PIXEL_SIZE (0.00126536 at focal length
// 1: f = 790.3 px, a horizontal opening angle of 44.09 degrees). The 2010 code also used 46.4
// degrees (`ez = 1/tan(46.4/2)`, B-Human's value too, ../shared/data/bhuman2009/README.md) and
// Aldebaran quotes 47.8. The real B-Human frames decide: fitting the field lines of frames 0-5
// (centre circle, halfway line, goal area) through our chain, 44.1 degrees leaves a robust RMS
// line residual of 9-17 mm against 13-20 mm for 46.4 and 17-22 mm for 47.8
// (`kinematics_overlay --compare-fov 42,44.1,46.4,47.8,50 0 1 2 3 4 5`).
// Pixel coordinates: u = column (right), v = row (down), pixel centres at integers, so the
// centre of a 640x480 image is (319.5, 239.5).
#pragma once

#include <cmath>

namespace kinematics {

enum class Camera { Top, Bottom };
inline constexpr const char* cameraName(Camera c) { return c == Camera::Top ? "top" : "bottom"; }

struct CameraIntrinsics {
  static constexpr int MAX_WIDTH = 1280;  // CameraGeometry's per-column arrays hold this many

  int width = 640;   // px
  int height = 480;  // px
  float horizontalFovRad = 0.76947285f;  // 2 atan(320 * 0.00126536): 44.09 degrees

  float focalPx() const { return 0.5f * static_cast<float>(width) / std::tan(0.5f * horizontalFovRad); }
  float cx() const { return 0.5f * static_cast<float>(width - 1); }
  float cy() const { return 0.5f * static_cast<float>(height - 1); }
};

}  // namespace kinematics
