#include "perception/kinematics/ForwardKinematics.hpp"

#include <cmath>

namespace kinematics {

using Eigen::Isometry3d;
using Eigen::Matrix3d;
using Eigen::Vector3d;
using J = body::Joints::JointCode;

Matrix3d rotX(double a) {
  const double c = std::cos(a), s = std::sin(a);
  Matrix3d m;
  m << 1, 0, 0, 0, c, -s, 0, s, c;
  return m;
}
Matrix3d rotY(double a) {
  const double c = std::cos(a), s = std::sin(a);
  Matrix3d m;
  m << c, 0, s, 0, 1, 0, -s, 0, c;
  return m;
}
Matrix3d rotZ(double a) {
  const double c = std::cos(a), s = std::sin(a);
  Matrix3d m;
  m << c, -s, 0, s, c, 0, 0, 0, 1;
  return m;
}

RigidTransform toPlain(const Isometry3d& t) {
  RigidTransform r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r.R[i][j] = static_cast<float>(t.linear()(i, j));
  r.t = {static_cast<float>(t.translation().x()), static_cast<float>(t.translation().y()),
         static_cast<float>(t.translation().z())};
  return r;
}

Isometry3d toEigen(const RigidTransform& r) {
  Isometry3d t = Isometry3d::Identity();
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) t.linear()(i, j) = r.R[i][j];
  t.translation() = Vector3d(r.t.x, r.t.y, r.t.z);
  return t;
}

namespace {

constexpr double QUARTER_PI = 0.78539816339744830962;

// A URDF joint: translate by its origin, then rotate.
Isometry3d joint(const Vector3d& origin, const Matrix3d& rotation) {
  Isometry3d t = Isometry3d::Identity();
  t.linear() = rotation;
  t.translation() = origin;
  return t;
}
Isometry3d translation(double x, double y, double z) {
  Isometry3d t = Isometry3d::Identity();
  t.translation() = Vector3d(x, y, z);
  return t;
}

// Rotation about the hip yaw-pitch axis (§6.6.1: tilted 45 degrees in the coronal plane).
// Left axis (0, 1, -1)/sqrt2 = Rx(pi/4)(-z); right axis (0, 1, 1)/sqrt2 = Rx(-pi/4)(z).
Matrix3d hipYawPitchRotation(Side side, double a) {
  if (side == Side::Left) return rotX(QUARTER_PI) * rotZ(-a) * rotX(-QUARTER_PI);
  return rotX(-QUARTER_PI) * rotZ(a) * rotX(QUARTER_PI);
}

double sign(Side s) { return s == Side::Left ? 1.0 : -1.0; }

struct LegLinks {
  Isometry3d pelvis, hip, thigh, tibia, anklePitch, ankle, sole;
};

LegLinks legLinks(Side side, const LegAngles& a) {
  using namespace model;
  LegLinks l;
  l.pelvis = joint(Vector3d(0, sign(side) * HIP_OFFSET_Y, -HIP_OFFSET_Z),
                   hipYawPitchRotation(side, a.hipYawPitch));
  l.hip = l.pelvis;
  l.hip.linear() = l.pelvis.linear() * rotX(a.hipRoll);
  l.thigh = l.hip;
  l.thigh.linear() = l.hip.linear() * rotY(a.hipPitch);
  l.tibia = l.thigh * joint(Vector3d(0, 0, -THIGH_LENGTH), rotY(a.kneePitch));
  l.anklePitch = l.tibia * joint(Vector3d(0, 0, -TIBIA_LENGTH), rotY(a.anklePitch));
  l.ankle = l.anklePitch;
  l.ankle.linear() = l.anklePitch.linear() * rotX(a.ankleRoll);
  l.sole = l.ankle * translation(0, 0, -FOOT_HEIGHT);
  return l;
}

struct ArmLinks {
  Isometry3d shoulder, bicep, elbow, foreArm, wrist, hand;
};

ArmLinks armLinks(Side side, double shoulderPitch, double shoulderRoll, double elbowYaw,
                  double elbowRoll) {
  using namespace model;
  ArmLinks l;
  l.shoulder = joint(Vector3d(0, sign(side) * SHOULDER_OFFSET_Y, SHOULDER_OFFSET_Z),
                     rotY(shoulderPitch));
  l.bicep = l.shoulder;
  l.bicep.linear() = l.shoulder.linear() * rotZ(shoulderRoll);
  l.elbow = l.bicep * joint(Vector3d(UPPER_ARM_LENGTH, 0, 0), rotX(elbowYaw));
  l.foreArm = l.elbow;
  l.foreArm.linear() = l.elbow.linear() * rotZ(elbowRoll);
  l.wrist = l.foreArm * translation(LOWER_ARM_LENGTH, 0, 0);  // wrist yaw 0
  l.hand = l.wrist * translation(HAND_OFFSET_X, 0, HAND_OFFSET_Z);
  return l;
}

Isometry3d neck(double headYaw) {
  return joint(Vector3d(0, 0, model::NECK_OFFSET_Z), rotZ(headYaw));
}

Isometry3d cameraOnHead(Camera camera, const CameraMountOffsets& o) {
  using namespace model;
  // §4.7: yaw and pitch offsets of the camera mount, added to the camera's own tilt.
  if (camera == Camera::Top)
    return joint(Vector3d(TOP_CAMERA_X, 0, TOP_CAMERA_Z),
                 rotZ(o.topYaw) * rotY(TOP_CAMERA_PITCH + o.topPitch));
  return joint(Vector3d(BOTTOM_CAMERA_X, 0, BOTTOM_CAMERA_Z),
               rotZ(o.bottomYaw) * rotY(BOTTOM_CAMERA_PITCH + o.bottomPitch));
}

}  // namespace

LegAngles legAngles(Side side, const JointAngles& j) {
  if (side == Side::Left)
    return {j[J::LHipYawPitch], j[J::LHipRoll],     j[J::LHipPitch],
            j[J::LKneePitch],   j[J::LAnklePitch], j[J::LAnkleRoll]};
  // One motor drives both hip yaw-pitch joints (§3.2): the right leg uses LHipYawPitch.
  return {j[J::LHipYawPitch], j[J::RHipRoll],     j[J::RHipPitch],
          j[J::RKneePitch],   j[J::RAnklePitch], j[J::RAnkleRoll]};
}

void setLegAngles(Side side, const LegAngles& a, JointAngles& j) {
  j[J::LHipYawPitch] = static_cast<float>(a.hipYawPitch);
  const bool left = side == Side::Left;
  j[left ? J::LHipRoll : J::RHipRoll] = static_cast<float>(a.hipRoll);
  j[left ? J::LHipPitch : J::RHipPitch] = static_cast<float>(a.hipPitch);
  j[left ? J::LKneePitch : J::RKneePitch] = static_cast<float>(a.kneePitch);
  j[left ? J::LAnklePitch : J::RAnklePitch] = static_cast<float>(a.anklePitch);
  j[left ? J::LAnkleRoll : J::RAnkleRoll] = static_cast<float>(a.ankleRoll);
}

Isometry3d soleInTorso(Side side, const LegAngles& leg) { return legLinks(side, leg).sole; }

Isometry3d cameraInTorso(Camera camera, double headYaw, double headPitch,
                         const CameraMountOffsets& offsets) {
  Isometry3d head = neck(headYaw);
  head.linear() = head.linear() * rotY(headPitch);
  return head * cameraOnHead(camera, offsets);
}

BodyPose forwardKinematics(const JointAngles& j, const CameraMountOffsets& offsets) {
  using namespace model;
  BodyPose p;
  p.link[Torso] = Isometry3d::Identity();
  p.link[Neck] = neck(j[J::HeadYaw]);
  p.link[Head] = p.link[Neck];
  p.link[Head].linear() = p.link[Neck].linear() * rotY(j[J::HeadPitch]);
  for (Camera c : {Camera::Top, Camera::Bottom})
    p.camera[static_cast<int>(c)] = p.link[Head] * cameraOnHead(c, offsets);

  for (Side s : BOTH_SIDES) {
    const LegLinks l = legLinks(s, legAngles(s, j));
    const bool left = s == Side::Left;
    p.link[left ? LPelvis : RPelvis] = l.pelvis;
    p.link[left ? LHip : RHip] = l.hip;
    p.link[left ? LThigh : RThigh] = l.thigh;
    p.link[left ? LTibia : RTibia] = l.tibia;
    p.link[left ? LAnklePitch : RAnklePitch] = l.anklePitch;
    p.link[left ? LAnkle : RAnkle] = l.ankle;
    p.sole[static_cast<int>(s)] = l.sole;

    const ArmLinks a =
        left ? armLinks(s, j[J::LShoulderPitch], j[J::LShoulderRoll], j[J::LElbowYaw],
                        j[J::LElbowRoll])
             : armLinks(s, j[J::RShoulderPitch], j[J::RShoulderRoll], j[J::RElbowYaw],
                        j[J::RElbowRoll]);
    p.link[left ? LShoulder : RShoulder] = a.shoulder;
    p.link[left ? LBicep : RBicep] = a.bicep;
    p.link[left ? LElbow : RElbow] = a.elbow;
    p.link[left ? LForeArm : RForeArm] = a.foreArm;
    p.link[left ? LWrist : RWrist] = a.wrist;
    p.hand[static_cast<int>(s)] = a.hand;
  }
  return p;
}

Vector3d centreOfMass(const BodyPose& pose) {
  Vector3d sum = Vector3d::Zero();
  double mass = 0;
  for (std::size_t i = 0; i < model::NUM_LINKS; ++i) {
    const auto& l = model::links[i];
    sum += l.massKg * (pose.link[i] * Vector3d(l.comMm[0], l.comMm[1], l.comMm[2]));
    mass += l.massKg;
  }
  return sum / mass;
}

}  // namespace kinematics
