#include "perception/kinematics/Kinematics.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "perception/kinematics/BodyExclusion.hpp"
#include "perception/kinematics/ForwardKinematics.hpp"
#include "perception/kinematics/LegChain.hpp"

namespace kinematics {

using Eigen::Isometry3d;
using Eigen::Vector3d;

namespace {

void checkIntrinsics(const CameraIntrinsics& in, const char* which) {
  const bool fovOk = std::isfinite(in.horizontalFovRad) && in.horizontalFovRad > 0 &&
                     in.horizontalFovRad < 3.14159265f;
  if (in.width < 1 || in.width > CameraIntrinsics::MAX_WIDTH || in.height < 1 ||
      in.height > 65535 || !fovOk)
    throw std::invalid_argument(std::string(which) + " camera intrinsics " +
                                std::to_string(in.width) + "x" + std::to_string(in.height) +
                                ", horizontal FOV " + std::to_string(in.horizontalFovRad) +
                                " rad: need width 1.." + std::to_string(CameraIntrinsics::MAX_WIDTH) +
                                ", height 1..65535, FOV in (0, pi)");
}

// Appendix A.2: the origin on the ground midway between the two soles, x midway between the
// feet's directions, z up. Built in the support sole's frame, whose x-y plane is the ground
// (§4.3); the other foot may be in the air, so it is projected onto the ground.
Isometry3d robotInSupportSole(const Isometry3d& otherInSupport) {
  const Vector3d o = otherInSupport.translation();
  const double otherYaw = std::atan2(otherInSupport.linear()(1, 0), otherInSupport.linear()(0, 0));
  Isometry3d r = Isometry3d::Identity();
  r.translation() = Vector3d(0.5 * o.x(), 0.5 * o.y(), 0);
  r.linear() = rotZ(0.5 * otherYaw);
  return r;
}

// The torso with the inertial unit's roll and pitch instead of the legs' (TorsoTilt::Imu): the
// Aldebaran angles are the Z-Y-X Euler angles of the torso over the ground (R = Rz Ry(pitch)
// Rx(roll)), so the legs' yaw is kept and the tilt replaced. The torso pivots about the support
// sole's origin, which stays where the legs put it on the ground.
Isometry3d tiltedByImu(const Isometry3d& torsoToRobot, const Isometry3d& soleInTorso, double roll,
                       double pitch) {
  const Eigen::Matrix3d& R = torsoToRobot.linear();
  const double yaw = std::atan2(R(1, 0), R(0, 0));
  Isometry3d t = Isometry3d::Identity();
  t.linear() = rotZ(yaw) * rotY(pitch) * rotX(roll);
  const Vector3d soleOnGround = torsoToRobot * soleInTorso.translation();
  t.translation() = soleOnGround - t.linear() * soleInTorso.translation();
  return t;
}

}  // namespace

std::array<float, 2> rollPitchOf(const RigidTransform& torsoToRobot) {
  const auto& R = torsoToRobot.R;
  return {std::atan2(R[2][1], R[2][2]), -std::asin(std::clamp(R[2][0], -1.0f, 1.0f))};
}

SupportFoot supportFootFromFsrs(const SensorValues& s) {
  using S = body::Sensors::SensorCode;
  const float left = s.sensors[S::LFootFsrFrontLeft] + s.sensors[S::LFootFsrFrontRight] +
                     s.sensors[S::LFootFsrRearLeft] + s.sensors[S::LFootFsrRearRight];
  const float right = s.sensors[S::RFootFsrFrontLeft] + s.sensors[S::RFootFsrFrontRight] +
                      s.sensors[S::RFootFsrRearLeft] + s.sensors[S::RFootFsrRearRight];
  return right > left ? SupportFoot::Right : SupportFoot::Left;
}

Kinematics::Kinematics(const KinematicsConfig& config, const CameraIntrinsics& top,
                       const CameraIntrinsics& bottom)
    : config_(config), intrinsics_{top, bottom} {
  checkIntrinsics(top, "top");
  checkIntrinsics(bottom, "bottom");
}

void Kinematics::update(const std::array<float, body::Joints::NUM>& joints, SupportFoot support,
                        RobotGeometry& out, const std::array<float, 2>* imuTilt) const {
  update(joints, support, out, imuTilt, config_.torsoTilt);
}

void Kinematics::update(const std::array<float, body::Joints::NUM>& joints, SupportFoot support,
                        RobotGeometry& out, const std::array<float, 2>* imuTilt, TorsoTilt tilt) const {
  geometry(legChain(joints, support), tilt == TorsoTilt::Imu ? imuTilt : nullptr, out);
}

LegChain Kinematics::legChain(const std::array<float, body::Joints::NUM>& joints, SupportFoot support) const {
  using J = body::Joints::JointCode;
  // §4.7 bodyPitchOffset: the torso leans forward on its legs by that much more than the
  // joint sensors say. Forward lean is a smaller (more negative) HipPitch with the feet fixed.
  JointAngles j = joints;
  const float lean = static_cast<float>(config_.bodyPitchOffsetRad());
  j[J::LHipPitch] -= lean;
  j[J::RHipPitch] -= lean;
  LegChain chain;
  chain.body = forwardKinematics(j, config_.mountOffsets());
  chain.support = support;
  const Side s = support == SupportFoot::Left ? Side::Left : Side::Right;
  const Side other = s == Side::Left ? Side::Right : Side::Left;
  const Isometry3d torsoInSupport = chain.body.soleOf(s).inverse();
  const Isometry3d robotInSupport = robotInSupportSole(torsoInSupport * chain.body.soleOf(other));
  chain.torsoToRobot = robotInSupport.inverse() * torsoInSupport;
  return chain;
}

namespace {

Isometry3d torsoWithTilt(const LegChain& chain, const std::array<float, 2>* tilt) {
  if (!tilt || !std::isfinite((*tilt)[0]) || !std::isfinite((*tilt)[1])) return chain.torsoToRobot;
  const Side s = chain.support == SupportFoot::Left ? Side::Left : Side::Right;
  return tiltedByImu(chain.torsoToRobot, chain.body.soleOf(s), (*tilt)[0], (*tilt)[1]);
}

}  // namespace

void Kinematics::geometry(const LegChain& chain, const std::array<float, 2>* tilt, RobotGeometry& out) const {
  const BodyPose& body = chain.body;
  const Isometry3d torsoToRobot = torsoWithTilt(chain, tilt);
  out.support = chain.support;
  out.torsoToRobot = toPlain(torsoToRobot);
  for (Side side : BOTH_SIDES)
    out.sole[static_cast<int>(side)] = toPlain(torsoToRobot * body.soleOf(side));
  const Vector3d com = torsoToRobot * centreOfMass(body);
  out.centreOfMass = {static_cast<float>(com.x()), static_cast<float>(com.y()),
                      static_cast<float>(com.z())};
  for (Camera c : {Camera::Top, Camera::Bottom}) {
    CameraGeometry& g = out.camera[static_cast<int>(c)];
    setCameraPose(g, c, intrinsics(c), toPlain(torsoToRobot * body.cameraOf(c)));
    projectBody(body, body.cameraOf(c), g);  // §4.6
  }
}

RigidTransform Kinematics::cameraToRobot(const LegChain& chain, Camera c, const std::array<float, 2>* tilt) const {
  return toPlain(torsoWithTilt(chain, tilt) * chain.body.cameraOf(c));
}

RobotGeometry Kinematics::update(const SensorValues& sensors) const {
  RobotGeometry g;
  const std::array<float, 2> imu = {sensors.sensors[body::Sensors::InertialAngleX],
                                    sensors.sensors[body::Sensors::InertialAngleY]};
  update(sensors.jointAngles, supportFootFromFsrs(sensors), g, &imu);
  return g;
}

}  // namespace kinematics
