#pragma once

#include <Eigen/Geometry>

#include "perception/kinematics/ForwardKinematics.hpp"
#include "perception/kinematics/RobotGeometry.hpp"

namespace kinematics {

// One frame's leg chain (§4.3): the whole body at the frame's joint angles (with §4.7's
// bodyPitchOffset) and the torso over the ground as the flat support foot puts it. The costly
// part of a frame's kinematics is the cameras' geometry (body exclusion, §4.6), so the stage
// computes this once, derives the torso tilt it wants from it (the legs', the IMU's or the
// fused one) and then the cameras once from that tilt (Kinematics::geometry).
struct LegChain {
  BodyPose body;
  SupportFoot support = SupportFoot::Left;
  Eigen::Isometry3d torsoToRobot = Eigen::Isometry3d::Identity();  // the legs' (§4.3)
};

}  // namespace kinematics
