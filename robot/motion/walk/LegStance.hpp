// The stance of the legs as the walks describe it (§6.6.1's stance variables, in millimetres
// rather than the report's mixed radians): for each foot, where its sole is relative to the
// point under its hip in the standing pose, and the torso's lean. LegStance turns that into
// the twelve leg angles with the kinematics' leg IK (LegIK.hpp), which replaces the report's
// closed form (Eq 6.1-6.10) and its iterative turning step (Eq 6.11) with exact solutions for
// the Nao V3.2 model, the shared HipYawPitch included.
#pragma once

#include <Eigen/Geometry>
#include <cstdint>

#include "perception/kinematics/ForwardKinematics.hpp"
#include "types/JointValues.hpp"

namespace walk {

// One sole relative to its nominal place (the STAND pose's sole), ground-aligned frame.
struct FootPose {
  double x = 0;    // mm forward
  double y = 0;    // mm left
  double z = 0;    // mm up (the lift)
  double yaw = 0;  // rad anticlockwise (a turning step opens the feet)
  // The ground this foot is placed on, tilted relative to the walk's ground frame (rad): the
  // swing foot is put down on the real ground while the torso sways (FastWalk measures it).
  double groundPitch = 0, groundRoll = 0;
};

struct Stance {
  FootPose left, right;
  double torsoPitch = 0;  // rad, + leans the torso forward over flat feet
};

class LegStance {
 public:
  // legBend: the crouch of §6.6.1 (30 degrees): hip pitch -bend, knee 2 bend, ankle -bend.
  explicit LegStance(double legBendRad);

  // Writes the leg joints (both hip yaw-pitch, roll, pitch, knee, ankle pitch and roll) of
  // `joints`. Returns false, leaving them untouched, when the stance is out of reach; a
  // solution that only breaks a joint limit is clamped into the limits and counted.
  bool solve(const Stance& stance, kinematics::JointAngles& joints);
  // solve(); when the stance is out of reach, `joints` becomes the last reachable solution (the
  // whole array as it was then), so a generator holds its last stance. Untouched if there was
  // none since forgetLast().
  void solveOrHoldLast(const Stance& stance, kinematics::JointAngles& joints);
  void forgetLast() { haveLast_ = false; }

  // The standing pose's sole in the torso frame, mm.
  const Eigen::Isometry3d& nominalSole(kinematics::Side s) const {
    return nominal_[s == kinematics::Side::Left ? 0 : 1];
  }
  double legBend() const { return legBend_; }
  double hipHeightMm() const { return -nominal_[0].translation().z(); }  // torso to sole

  std::uint64_t unreachable() const { return unreachable_; }
  std::uint64_t clamped() const { return clamped_; }

  // The sole in the torso frame for a foot pose and torso lean.
  Eigen::Isometry3d soleTarget(kinematics::Side s, const FootPose& f, double torsoPitch) const;

 private:
  double legBend_;
  Eigen::Isometry3d nominal_[2];
  std::uint64_t unreachable_ = 0, clamped_ = 0;
  kinematics::JointAngles last_{};
  bool haveLast_ = false;
};

// The walks' stiffness: the legs at `leg`, the arms and the head at `arm` (both walks hold the
// arms and head softer than the legs that carry the robot).
void setWalkStiffness(JointValues& j, float arm, float leg);

}  // namespace walk
