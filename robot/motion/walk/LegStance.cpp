#include "motion/walk/LegStance.hpp"

#include <algorithm>
#include <cmath>

#include "perception/kinematics/LegIK.hpp"

namespace walk {

using kinematics::Side;

namespace {

void clampLeg(Side side, kinematics::LegAngles& a) {
  namespace J = body::Joints;
  const bool left = side == Side::Left;
  auto c = [](double& v, J::JointCode j) {
    v = std::clamp(v, static_cast<double>(J::limits[j].min), static_cast<double>(J::limits[j].max));
  };
  c(a.hipYawPitch, J::LHipYawPitch);
  c(a.hipRoll, left ? J::LHipRoll : J::RHipRoll);
  c(a.hipPitch, left ? J::LHipPitch : J::RHipPitch);
  c(a.kneePitch, left ? J::LKneePitch : J::RKneePitch);
  c(a.anklePitch, left ? J::LAnklePitch : J::RAnklePitch);
  c(a.ankleRoll, left ? J::LAnkleRoll : J::RAnkleRoll);
}

}  // namespace

LegStance::LegStance(double legBendRad) : legBend_(legBendRad) {
  kinematics::LegAngles a;
  a.hipPitch = -legBendRad;
  a.kneePitch = 2 * legBendRad;
  a.anklePitch = -legBendRad;
  nominal_[0] = kinematics::soleInTorso(Side::Left, a);
  nominal_[1] = kinematics::soleInTorso(Side::Right, a);
}

Eigen::Isometry3d LegStance::soleTarget(Side s, const FootPose& f, double torsoPitch) const {
  // Ground-aligned frame at the torso origin: the torso is pitched by torsoPitch in it, so
  // torso coordinates are Ry(-pitch) of ground ones.
  const Eigen::Isometry3d& n = nominalSole(s);
  Eigen::Isometry3d g = Eigen::Isometry3d::Identity();
  g.translation() = n.translation() + Eigen::Vector3d(f.x, f.y, f.z);
  g.linear() = kinematics::rotZ(f.yaw);
  Eigen::Isometry3d lean = Eigen::Isometry3d::Identity();
  lean.linear() = kinematics::rotY(-(torsoPitch + f.groundPitch)) * kinematics::rotX(-f.groundRoll);
  return lean * g;
}

void LegStance::solveOrHoldLast(const Stance& stance, kinematics::JointAngles& joints) {
  if (solve(stance, joints)) {
    last_ = joints;
    haveLast_ = true;
  } else if (haveLast_) {
    joints = last_;
  }
}

bool LegStance::solve(const Stance& st, kinematics::JointAngles& joints) {
  const Eigen::Isometry3d l = soleTarget(Side::Left, st.left, st.torsoPitch);
  const Eigen::Isometry3d r = soleTarget(Side::Right, st.right, st.torsoPitch);
  kinematics::LegAngles la, ra;
  const bool noTurn = st.left.yaw == 0 && st.right.yaw == 0;
  kinematics::LegIKResult lr, rr;
  if (noTurn) {
    // Unrotated feet need no hip yaw-pitch: each leg alone, in closed form (a tilted ground
    // changes the sole's plane, which five joints still meet exactly).
    lr = kinematics::solveLegWithHipYawPitch(Side::Left, l, 0.0);
    rr = kinematics::solveLegWithHipYawPitch(Side::Right, r, 0.0);
  } else {
    const kinematics::LegsIKResult both = kinematics::solveLegs(l, r);
    lr = both.leg[0];
    rr = both.leg[1];
  }
  auto pick = [&](Side side, const kinematics::LegIKResult& res, kinematics::LegAngles& out) {
    if (res.ok()) {
      out = res.best();
      return true;
    }
    if (res.status == kinematics::IKStatus::OutsideJointLimits) {
      out = res.outOfLimits;
      clampLeg(side, out);
      ++clamped_;
      return true;
    }
    return false;
  };
  if (!pick(Side::Left, lr, la) || !pick(Side::Right, rr, ra)) {
    ++unreachable_;
    return false;
  }
  // Both legs share one hip yaw-pitch motor; with no turn both answers are 0.
  kinematics::setLegAngles(Side::Right, ra, joints);
  kinematics::setLegAngles(Side::Left, la, joints);
  return true;
}

void setWalkStiffness(JointValues& j, float arm, float leg) {
  namespace J = body::Joints;
  for (std::size_t i = 0; i < J::NUM; ++i) {
    const bool isArm = (i >= J::LShoulderPitch && i <= J::LElbowRoll) || i >= J::RShoulderPitch;
    j.stiffnesses[i] = isArm ? arm : leg;
  }
  j.stiffnesses[J::HeadYaw] = j.stiffnesses[J::HeadPitch] = arm;
}

}  // namespace walk
