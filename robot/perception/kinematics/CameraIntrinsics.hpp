// The Nao V3's two cameras and their pinhole model. Plain data, no Eigen: vision includes it.
//
// Defaults (§3.2 of the digest, and the 2009/2010 teams' model in
// ../shared/data/bhuman2009/README.md): 640x480 per camera, square pixels, horizontal opening
// angle 46.4 degrees, principal point at the image centre. The 2010 code's projection uses the
// 46.4 degrees (`ez = 1/tan(46.4/2)`); its PIXEL_SIZE (0.00126536 at focal length 1, 44.1
// degrees) is the other candidate. utils/kinematics/kinematics_overlay fits the field lines of
// the real B-Human frames with both and 46.4 fits better (see that tool's report), so it is the
// default.
//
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
  float horizontalFovRad = 46.4f * 3.14159265358979f / 180.0f;

  float focalPx() const { return 0.5f * static_cast<float>(width) / std::tan(0.5f * horizontalFovRad); }
  float cx() const { return 0.5f * static_cast<float>(width - 1); }
  float cy() const { return 0.5f * static_cast<float>(height - 1); }
};

}  // namespace kinematics
