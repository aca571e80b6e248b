// Leg inverse kinematics for motion (§6.6.1): sole pose in the torso frame -> six leg angles.
//
// - solveLeg: the full 6-D target (position and orientation) for one leg, HipYawPitch free.
//   Closed form: the knee from the hip-ankle distance (the report's cosine rule, Eq 6.4-6.8),
//   the ankle pitch and roll from the hip as seen from the foot, then HipYawPitch, HipRoll and
//   HipPitch as a Z-X-Y decomposition about the 45-degree hip axis. With no turn the answer has
//   HipYawPitch = 0, AnkleRoll = -HipRoll and Hip+Knee+Ankle pitch = 0 (Eq 6.9, 6.10: foot flat).
// - solveLegWithHipYawPitch: the turning case. One motor drives both hip yaw-pitch joints
//   (§6.6.1), so once it is set the leg has five joints left: the ankle position and the sole's
//   plane (foot flat) are met exactly, again in closed form (the report iterated three times with
//   damped least squares, Eq 6.11, to the same end); the foot's remaining yaw error is reported.
// - solveLegs: both feet with the shared HipYawPitch. Each candidate HipYawPitch gives exact
//   positions and sole planes for both feet; Gauss-Newton on HipYawPitch then minimises the sum
//   of the two squared yaw errors, iterating until the step is below 1e-10 rad (at most 20
//   iterations; 3 or 4 in practice). Targets made by one real configuration are met exactly.
//
// Unreachable targets are never answered silently: the status says why (too far, too close,
// or the exact solution breaks a joint limit, naming the joint).
#pragma once

#include <Eigen/Geometry>
#include <array>
#include <string>

#include "perception/kinematics/ForwardKinematics.hpp"

namespace kinematics {

enum class IKStatus {
  Ok,
  TooFar,              // ankle further from the hip than thigh + tibia
  TooClose,            // closer than |thigh - tibia|
  Degenerate,          // an ankle or hip roll of exactly +-90 degrees (a foot on its side)
  OutsideJointLimits,  // an exact solution exists but breaks a joint limit
};
const char* ikStatusName(IKStatus s);

struct LegIKResult {
  IKStatus status = IKStatus::Degenerate;
  int count = 0;                       // solutions within the joint limits
  std::array<LegAngles, 2> solutions;  // [0] preferred: knee bent forward
  // OutsideJointLimits: the exact solution that breaks them, and the worst joint.
  LegAngles outOfLimits;
  body::Joints::JointCode violatedJoint = body::Joints::LHipYawPitch;
  double violationRad = 0;  // how far outside its range
  double yawErrorRad = 0;   // solveLegWithHipYawPitch: the foot's yaw missing from the target
  double hipToAnkleMm = 0;  // the distance the knee had to make

  bool ok() const { return status == IKStatus::Ok; }
  const LegAngles& best() const { return solutions[0]; }
};

LegIKResult solveLeg(Side side, const Eigen::Isometry3d& soleInTorso);
LegIKResult solveLegWithHipYawPitch(Side side, const Eigen::Isometry3d& soleInTorso,
                                    double hipYawPitch);

struct LegsIKResult {
  IKStatus status = IKStatus::Degenerate;
  std::array<LegIKResult, 2> leg;  // [Side]; each with its yaw error
  double hipYawPitch = 0;
  int iterations = 0;
  bool ok() const { return status == IKStatus::Ok; }
};
LegsIKResult solveLegs(const Eigen::Isometry3d& leftSole, const Eigen::Isometry3d& rightSole);

// "left leg: too far (ankle 215.3 mm from the hip, at most 202.9)" etc. For logs and tools.
std::string describe(Side side, const LegIKResult& r);

// Whether a leg angle set respects the motor limits (body::Joints::limits), with `slack` rad.
bool withinLimits(Side side, const LegAngles& a, double slack = 1e-6);

}  // namespace kinematics
