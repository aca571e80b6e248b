// Forward kinematics of the Nao V3 (§4.3, Appendix B): every link, both soles, both hands, the
// head and both cameras in the torso frame, from the 21 joint angles (Aldebaran names and signs,
// rad). Lengths in mm. Uses the URDF's joint-by-joint transforms (NaoModel.hpp) rather than
// the report's mDH tables, which are partly garbled or missing (digest §1.10); both describe
// the same chains.
//
// Eigen types appear here because motion (IK, CoM) wants real matrix algebra; the per-frame
// perception struct (CameraGeometry.hpp) is plain data and does not include Eigen.
#pragma once

#include <Eigen/Geometry>
#include <array>

#include "perception/kinematics/CameraGeometry.hpp"
#include "perception/kinematics/CameraIntrinsics.hpp"
#include "perception/kinematics/KinematicsConfig.hpp"
#include "perception/kinematics/NaoModel.hpp"
#include "types/body.hpp"

namespace kinematics {

using JointAngles = std::array<float, body::Joints::NUM>;  // rad, body::Joints order

enum class Side { Left, Right };
inline constexpr std::array<Side, 2> BOTH_SIDES = {Side::Left, Side::Right};
inline constexpr const char* sideName(Side s) { return s == Side::Left ? "left" : "right"; }

// The whole body at one set of joint angles, torso frame.
struct BodyPose {
  std::array<Eigen::Isometry3d, model::NUM_LINKS> link;  // each link's own frame (NaoModel)
  std::array<Eigen::Isometry3d, 2> sole;  // [Side]: URDF l_sole/r_sole, under the ankle
  std::array<Eigen::Isometry3d, 2> hand;  // [Side]: URDF l_gripper/r_gripper (wrist yaw 0:
                                          // the 2010 joint set has no wrist, §3.2)
  std::array<Eigen::Isometry3d, 2> camera;  // [Camera]: x optical axis, y left, z up

  const Eigen::Isometry3d& soleOf(Side s) const { return sole[static_cast<int>(s)]; }
  const Eigen::Isometry3d& handOf(Side s) const { return hand[static_cast<int>(s)]; }
  const Eigen::Isometry3d& cameraOf(Camera c) const { return camera[static_cast<int>(c)]; }
  const Eigen::Isometry3d& head() const { return link[model::Head]; }
};

BodyPose forwardKinematics(const JointAngles& joints, const CameraMountOffsets& offsets = {});

// One leg alone: the sole in the torso frame for the six leg angles (hyp = the shared
// HipYawPitch). The IK's inverse; cheap enough for the motion thread.
struct LegAngles {
  double hipYawPitch = 0, hipRoll = 0, hipPitch = 0, kneePitch = 0, anklePitch = 0,
         ankleRoll = 0;
};
Eigen::Isometry3d soleInTorso(Side side, const LegAngles& leg);
LegAngles legAngles(Side side, const JointAngles& joints);
void setLegAngles(Side side, const LegAngles& leg, JointAngles& joints);  // writes LHipYawPitch

// The head-to-camera chain alone (torso frame), for the perception update.
Eigen::Isometry3d cameraInTorso(Camera camera, double headYaw, double headPitch,
                                const CameraMountOffsets& offsets = {});

// Whole-robot centre of mass in the torso frame (mm) from the URDF masses (NaoModel.hpp).
Eigen::Vector3d centreOfMass(const BodyPose& pose);

// The plain per-frame transform (CameraGeometry.hpp) and Eigen's, both ways.
RigidTransform toPlain(const Eigen::Isometry3d& t);
Eigen::Isometry3d toEigen(const RigidTransform& r);

// Elementary rotations about the frame's own axes (rad), right-handed.
Eigen::Matrix3d rotX(double a);
Eigen::Matrix3d rotY(double a);
Eigen::Matrix3d rotZ(double a);

}  // namespace kinematics
