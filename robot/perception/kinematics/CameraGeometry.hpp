// One camera's geometry for one frame (§4.3-4.6), in the robot-relative frame of Appendix A.2
// (origin on the ground midway between the feet, x forward, y left, z up; mm, rad). Vision gets
// this plain struct once per frame from the kinematics stage and asks it:
//   pixel -> ray -> ground (or a plane at a given height: a ball centre, a post top),
//   robot-relative point -> pixel, distance and heading of a pixel (§4.4),
//   the horizon (§4.5) and the body-exclusion row of each column (§4.6).
// No Eigen, no allocation; trivially copyable.
#pragma once

#include <array>
#include <cstdint>
#include <optional>

#include "perception/kinematics/CameraIntrinsics.hpp"
#include "types/Coords.hpp"

namespace kinematics {

struct Pixel {
  float u = 0;  // column, right
  float v = 0;  // row, down
};

struct Point3 {
  float x = 0, y = 0, z = 0;  // mm
};

// A rigid transform in plain floats: p' = R p + t.
struct RigidTransform {
  std::array<std::array<float, 3>, 3> R{{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}};
  Point3 t;

  Point3 apply(const Point3& p) const;
  Point3 applyInverse(const Point3& p) const;  // R^T (p - t)
};

// §4.5: the image of the ground plane's line at infinity. Pixels with a*u + b*v + c > 0 look
// above it (their rays rise in the robot-relative frame), < 0 below, = 0 on it.
struct HorizonLine {
  float a = 0, b = 0, c = 0;
  bool exists = false;    // false if the camera looks straight up or down
  float leftRow = 0;      // v at u = 0 (step 4 of §4.5; may lie outside the image)
  float rightRow = 0;     // v at u = width - 1

  float side(float u, float v) const { return a * u + b * v + c; }
  // The row of the horizon in column u (+-infinity if the horizon is vertical in the image).
  float rowAt(float u) const;
};

struct CameraGeometry {
  Camera camera = Camera::Top;
  CameraIntrinsics intrinsics;
  float focalPx = 1, cx = 0, cy = 0;  // from the intrinsics, cached

  // Camera pose in the robot-relative frame: R's columns are the camera's x (optical axis),
  // y (left in the image) and z (up in the image) axes; t is the camera centre (mm).
  RigidTransform cameraToRobot;

  HorizonLine horizon;

  // §4.6: in column u, rows >= bodyRow[u] show the robot itself (height: nothing of it).
  std::array<std::uint16_t, CameraIntrinsics::MAX_WIDTH> bodyRow{};

  // --- Queries ---
  float heightMm() const { return cameraToRobot.t.z; }
  // The optical axis's angle below the horizontal (rad; positive looks down).
  float pitchRad() const;
  // Direction (not normalised) of the ray through a pixel, robot-relative.
  Point3 pixelToRay(float u, float v) const;
  // Where the pixel's ray meets the plane z = heightMm (0: the ground). Empty if the ray is
  // parallel to it or meets it behind the camera (e.g. a ground pixel above the horizon).
  std::optional<Point3> pixelToPlane(float u, float v, float heightMm = 0) const;
  // §4.4: distance (mm) and heading (rad) from the robot-relative origin of that point.
  std::optional<RRCoord> pixelToRR(float u, float v, float heightMm = 0) const;
  // The pixel a robot-relative point appears at; empty if it is not in front of the camera.
  // The pixel may lie outside the image: check with inImage().
  std::optional<Pixel> robotToPixel(const Point3& p) const;
  bool inImage(const Pixel& p) const;
  bool aboveHorizon(float u, float v) const { return horizon.side(u, v) > 0; }
  bool isBody(int u, int v) const;
};

// Field (Appendix A.1) <-> robot-relative, given the robot's field pose; z is unchanged.
Point3 fieldToRobot(const AbsCoord& robot, const Point3& field);
Point3 robotToField(const AbsCoord& robot, const Point3& rr);

// Fills the intrinsics, the pose and the horizon; the body rows are left "no body".
// `R` rows are row-major, camera axes in columns.
void setCameraPose(CameraGeometry& g, Camera camera, const CameraIntrinsics& intrinsics,
                   const RigidTransform& cameraToRobot);

}  // namespace kinematics
