#include "perception/kinematics/LegIK.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace kinematics {

using Eigen::Isometry3d;
using Eigen::Matrix3d;
using Eigen::Vector3d;
using J = body::Joints::JointCode;

namespace {

constexpr double PI = 3.14159265358979323846;
constexpr double QUARTER_PI = PI / 4;
constexpr double L1 = model::THIGH_LENGTH;
constexpr double L2 = model::TIBIA_LENGTH;
// Rounding slack on the reach: a target made by FK at a straight knee may come back a hair
// beyond thigh + tibia.
constexpr double REACH_SLACK_MM = 1e-7;

double wrap(double a) { return std::remainder(a, 2 * PI); }

Vector3d hipOrigin(Side side) {
  return Vector3d(0, side == Side::Left ? model::HIP_OFFSET_Y : -model::HIP_OFFSET_Y,
                  -model::HIP_OFFSET_Z);
}

// The same axis construction as ForwardKinematics.cpp.
Matrix3d hipYawPitchRotation(Side side, double a) {
  if (side == Side::Left) return rotX(QUARTER_PI) * rotZ(-a) * rotX(-QUARTER_PI);
  return rotX(-QUARTER_PI) * rotZ(a) * rotX(QUARTER_PI);
}

Vector3d ankleOf(const Isometry3d& sole) {
  return sole * Vector3d(0, 0, model::FOOT_HEIGHT);
}

std::array<J, 6> legJoints(Side side) {
  if (side == Side::Left)
    return {J::LHipYawPitch, J::LHipRoll,    J::LHipPitch,
            J::LKneePitch,   J::LAnklePitch, J::LAnkleRoll};
  return {J::LHipYawPitch, J::RHipRoll, J::RHipPitch, J::RKneePitch, J::RAnklePitch, J::RAnkleRoll};
}

std::array<double, 6> asArray(const LegAngles& a) {
  return {a.hipYawPitch, a.hipRoll, a.hipPitch, a.kneePitch, a.anklePitch, a.ankleRoll};
}

// The worst limit violation, or 0 if within.
double worstViolation(Side side, const LegAngles& a, J& joint) {
  const auto js = legJoints(side);
  const auto v = asArray(a);
  double worst = 0;
  for (int i = 0; i < 6; ++i) {
    const auto& lim = body::Joints::limits[js[i]];
    const double over = std::max(static_cast<double>(lim.min) - v[i], v[i] - static_cast<double>(lim.max));
    if (over > worst) {
      worst = over;
      joint = js[i];
    }
  }
  return worst;
}

// The knee for a hip-ankle distance d (cosine rule, §6.6.1 Eq 6.4-6.5): the interior angle
// at the knee is acos((L1^2 + L2^2 - d^2) / (2 L1 L2)); the joint angle is its supplement.
IKStatus kneeFor(double d, double& knee) {
  if (d > L1 + L2 + REACH_SLACK_MM) return IKStatus::TooFar;
  if (d < std::abs(L1 - L2) - REACH_SLACK_MM) return IKStatus::TooClose;
  const double c = std::clamp((L1 * L1 + L2 * L2 - d * d) / (2 * L1 * L2), -1.0, 1.0);
  knee = PI - std::acos(c);
  return IKStatus::Ok;
}

// Keeps the candidates within the limits, preferring the knee bent forward; fills the
// out-of-limits report from the least bad one otherwise.
void collect(Side side, const LegAngles* candidates, int n, LegIKResult& r) {
  double leastBad = 1e300;
  for (int i = 0; i < n; ++i) {
    J joint = J::LHipYawPitch;
    const double v = worstViolation(side, candidates[i], joint);
    if (v <= 1e-6) {
      r.solutions[r.count++] = candidates[i];
    } else if (v < leastBad) {
      leastBad = v;
      r.outOfLimits = candidates[i];
      r.violatedJoint = joint;
      r.violationRad = v;
    }
  }
  r.status = r.count > 0 ? IKStatus::Ok : IKStatus::OutsideJointLimits;
}

}  // namespace

const char* ikStatusName(IKStatus s) {
  switch (s) {
    case IKStatus::Ok: return "ok";
    case IKStatus::TooFar: return "too far";
    case IKStatus::TooClose: return "too close";
    case IKStatus::Degenerate: return "degenerate";
    case IKStatus::OutsideJointLimits: return "outside joint limits";
  }
  return "?";
}

bool withinLimits(Side side, const LegAngles& a, double slack) {
  J joint;
  return worstViolation(side, a, joint) <= slack;
}

LegIKResult solveLeg(Side side, const Isometry3d& sole) {
  LegIKResult r;
  const Matrix3d& Rf = sole.linear();
  const Vector3d p = ankleOf(sole) - hipOrigin(side);  // hip -> ankle, torso frame
  r.hipToAnkleMm = p.norm();
  double kneeUp = 0;
  r.status = kneeFor(r.hipToAnkleMm, kneeUp);
  if (r.status != IKStatus::Ok) return r;

  // The hip seen from the foot depends on knee, ankle pitch and roll only:
  // q = Rf^T (ankle - hip) = Rx(-Ar) [Ry(-Kp-Ap) (0,0,-L1) + Ry(-Ap) (0,0,-L2)].
  const Vector3d q = Rf.transpose() * p;
  // Rx(Ar) q must lie in the foot's sagittal plane: tan Ar = q_y / q_z. The branch within
  // +-90 degrees is the only one inside the ankle roll's range.
  if (std::abs(q.z()) < 1e-9 * r.hipToAnkleMm) {
    r.status = IKStatus::Degenerate;
    return r;
  }
  const double ankleRoll = std::atan(q.y() / q.z());
  const Vector3d s = rotX(ankleRoll) * q;  // in the foot's sagittal plane (s.y = 0)


  LegAngles candidates[2];
  int n = 0;
  for (double knee : {kneeUp, -kneeUp}) {
    if (n == 1 && kneeUp == 0) break;  // straight leg: one solution
    // w = Ry(-Kp)(0,0,-L1) + (0,0,-L2); s = Ry(-Ap) w, and Ry(t) adds t to atan2(x, z).
    const Vector3d w(L1 * std::sin(knee), 0, -L1 * std::cos(knee) - L2);
    const double anklePitch = wrap(std::atan2(w.x(), w.z()) - std::atan2(s.x(), s.z()));
    // What is left for the hip: N = R_hyp Rx(Hr) Ry(Hp).
    const Matrix3d N = Rf * rotX(-ankleRoll) * rotY(-(knee + anklePitch));
    // Left: Rx(-pi/4) N = Rz(-Hyp) Rx(Hr - pi/4) Ry(Hp); right: Rx(pi/4) N = Rz(Hyp) Rx(Hr + pi/4) Ry(Hp).
    const bool left = side == Side::Left;
    const Matrix3d A = rotX(left ? -QUARTER_PI : QUARTER_PI) * N;
    // Z-X-Y angles; the other branch (alpha -> pi - alpha) puts HipRoll beyond +-90 degrees.
    const double alpha = std::asin(std::clamp(A(2, 1), -1.0, 1.0));
    const double beta = std::atan2(-A(2, 0), A(2, 2));
    const double gamma = std::atan2(-A(0, 1), A(1, 1));
    LegAngles a;
    a.hipYawPitch = left ? -gamma : gamma;
    a.hipRoll = left ? alpha + QUARTER_PI : alpha - QUARTER_PI;
    a.hipPitch = beta;
    a.kneePitch = knee;
    a.anklePitch = anklePitch;
    a.ankleRoll = ankleRoll;
    candidates[n++] = a;
  }
  collect(side, candidates, n, r);
  return r;
}

LegIKResult solveLegWithHipYawPitch(Side side, const Isometry3d& sole, double hyp) {
  LegIKResult r;
  const Matrix3d Rhyp = hipYawPitchRotation(side, hyp);
  // Hip -> ankle in the frame after HipYawPitch: p' = Rx(Hr) Ry(Hp) [(0,0,-L1) + Ry(Kp)(0,0,-L2)].
  const Vector3d p = Rhyp.transpose() * (ankleOf(sole) - hipOrigin(side));
  r.hipToAnkleMm = p.norm();
  double kneeUp = 0;
  r.status = kneeFor(r.hipToAnkleMm, kneeUp);
  if (r.status != IKStatus::Ok) return r;
  if (std::abs(p.z()) < 1e-9 * r.hipToAnkleMm) {  // HipRoll would be +-90 degrees
    r.status = IKStatus::Degenerate;
    return r;
  }
  const Vector3d normal = sole.linear().col(2);  // the sole's up direction, torso frame

  LegAngles candidates[2];
  int n = 0;
  for (double knee : {kneeUp, -kneeUp}) {
    if (n == 1 && kneeUp == 0) break;
    const Vector3d v(-L2 * std::sin(knee), 0, -L1 - L2 * std::cos(knee));
    // Rx(Hr) (m, 0, nz) = (m, -nz sin Hr, nz cos Hr): the branch with |Hr| < 90 degrees
    // (nz < 0 when the ankle is below the hip, the usual case).
    LegAngles a;
    a.hipYawPitch = hyp;
    a.hipRoll = -std::atan(p.y() / p.z());
    const double nz = p.z() / std::cos(a.hipRoll);
    a.hipPitch = wrap(std::atan2(p.x(), nz) - std::atan2(v.x(), v.z()));
    a.kneePitch = knee;
    // Ankle pitch and roll put the sole's normal where the target wants it (§6.6.1: "keep
    // the foot parallel to the ground"): B = Ry(Ap) Rx(Ar) z = (cos Ar sin Ap, -sin Ar, cos Ar cos Ap).
    const Matrix3d shin = Rhyp * rotX(a.hipRoll) * rotY(a.hipPitch + knee);
    const Vector3d B = shin.transpose() * normal;
    a.ankleRoll = std::asin(std::clamp(-B.y(), -1.0, 1.0));
    a.anklePitch = std::atan2(B.x(), B.z());
    candidates[n++] = a;
  }
  collect(side, candidates, n, r);
  // The yaw the shared motor could not give: the rotation between target and reached sole,
  // which is about the (common) sole normal.
  const LegAngles& a = r.ok() ? r.solutions[0] : r.outOfLimits;
  const Matrix3d E = sole.linear().transpose() * soleInTorso(side, a).linear();
  r.yawErrorRad = std::atan2(E(1, 0), E(0, 0));
  return r;
}

LegsIKResult solveLegs(const Isometry3d& leftSole, const Isometry3d& rightSole) {
  LegsIKResult out;
  const LegIKResult freeLeft = solveLeg(Side::Left, leftSole);
  const LegIKResult freeRight = solveLeg(Side::Right, rightSole);
  // Start halfway between what each leg would want on its own (when each can be solved).
  auto wanted = [](const LegIKResult& r, double& h) {
    if (r.ok()) h = r.solutions[0].hipYawPitch;
    else if (r.status == IKStatus::OutsideJointLimits) h = r.outOfLimits.hipYawPitch;
    else return false;
    return true;
  };
  double hl = 0, hr = 0;
  const bool haveL = wanted(freeLeft, hl), haveR = wanted(freeRight, hr);
  double h = haveL && haveR ? 0.5 * (hl + hr) : haveL ? hl : haveR ? hr : 0.0;

  auto residual = [&](double hyp, LegIKResult& l, LegIKResult& r) {
    l = solveLegWithHipYawPitch(Side::Left, leftSole, hyp);
    r = solveLegWithHipYawPitch(Side::Right, rightSole, hyp);
    return Eigen::Vector2d(l.yawErrorRad, r.yawErrorRad);
  };
  LegIKResult l, r;
  constexpr double STEP = 1e-6;  // rad, for the numerical derivative
  for (out.iterations = 1; out.iterations <= 20; ++out.iterations) {
    LegIKResult lp, rp, lm, rm;
    const Eigen::Vector2d e = residual(h, l, r);
    if (l.status == IKStatus::TooFar || l.status == IKStatus::TooClose ||
        l.status == IKStatus::Degenerate || r.status == IKStatus::TooFar ||
        r.status == IKStatus::TooClose || r.status == IKStatus::Degenerate)
      break;
    const Eigen::Vector2d d = (residual(h + STEP, lp, rp) - residual(h - STEP, lm, rm)) / (2 * STEP);
    if (d.squaredNorm() < 1e-12) break;
    const double dh = -d.dot(e) / d.squaredNorm();
    h += dh;
    if (std::abs(dh) < 1e-10) {
      residual(h, l, r);
      break;
    }
  }
  out.hipYawPitch = h;
  out.leg = {l, r};
  out.status = l.status != IKStatus::Ok ? l.status : r.status;
  return out;
}

std::string describe(Side side, const LegIKResult& r) {
  char buf[256];
  const char* leg = side == Side::Left ? "left leg" : "right leg";
  switch (r.status) {
    case IKStatus::Ok:
      std::snprintf(buf, sizeof buf, "%s: ok, %d solution(s)", leg, r.count);
      break;
    case IKStatus::TooFar:
      std::snprintf(buf, sizeof buf, "%s: too far (ankle %.2f mm from the hip, at most %.2f)", leg,
                    r.hipToAnkleMm, L1 + L2);
      break;
    case IKStatus::TooClose:
      std::snprintf(buf, sizeof buf, "%s: too close (ankle %.2f mm from the hip, at least %.2f)",
                    leg, r.hipToAnkleMm, std::abs(L1 - L2));
      break;
    case IKStatus::Degenerate:
      std::snprintf(buf, sizeof buf, "%s: degenerate (a hip or ankle roll of 90 degrees)", leg);
      break;
    case IKStatus::OutsideJointLimits: {
      const auto& lim = body::Joints::limits[r.violatedJoint];
      const auto v = asArray(r.outOfLimits);
      const auto js = legJoints(side);
      double value = 0;
      for (int i = 0; i < 6; ++i)
        if (js[i] == r.violatedJoint) value = v[i];
      std::snprintf(buf, sizeof buf, "%s: outside joint limits (%s would be %.4f rad, range %.4f..%.4f)",
                    leg, std::string(body::Joints::names[r.violatedJoint]).c_str(), value, lim.min,
                    lim.max);
      break;
    }
  }
  return buf;
}

}  // namespace kinematics
