// What the kinematics stage publishes each cycle (§4.3), plain data: the support foot, the
// torso, both soles, the centre of mass and both cameras' geometry, robot-relative. Part of
// the header-only type target rs_kinematics_types, so the blackboard carries it without
// linking the kinematics code.
#pragma once

#include <array>

#include "perception/kinematics/CameraGeometry.hpp"
#include "perception/kinematics/CameraIntrinsics.hpp"

namespace kinematics {

enum class SupportFoot { Left, Right };

struct RobotGeometry {
  SupportFoot support = SupportFoot::Left;
  RigidTransform torsoToRobot;              // the torso frame's pose, robot-relative
  std::array<RigidTransform, 2> sole;       // [Side]: both soles, robot-relative
  Point3 centreOfMass;                      // mm, robot-relative
  std::array<CameraGeometry, 2> camera;     // [Camera]

  const CameraGeometry& cameraOf(Camera c) const { return camera[static_cast<int>(c)]; }
};

}  // namespace kinematics
