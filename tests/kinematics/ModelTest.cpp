// The embedded model (NaoModel.hpp) and the forward kinematics against the URDF itself:
// every constant, the zero-pose numbers the issue names, random poses against a generic
// URDF-tree walk, and the centre of mass.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "UrdfModel.hpp"
#include "perception/kinematics/ForwardKinematics.hpp"

using namespace kinematics;
using J = body::Joints::JointCode;

namespace {

const urdf::Model& theModel() {
  static const urdf::Model m = urdf::load(urdf::modelPath());
  return m;
}

Eigen::Vector3d mm(const urdf::Joint& j) { return 1000.0 * j.xyz; }

std::map<std::string, double> byName(const JointAngles& q) {
  std::map<std::string, double> m;
  for (std::size_t i = 0; i < body::Joints::NUM; ++i) m[std::string(body::Joints::names[i])] = q[i];
  return m;
}

JointAngles randomPose(std::mt19937& rng) {
  JointAngles q{};
  for (std::size_t i = 0; i < body::Joints::NUM; ++i) {
    std::uniform_real_distribution<float> d(body::Joints::limits[i].min, body::Joints::limits[i].max);
    q[i] = d(rng);
  }
  return q;
}

void expectPose(const Eigen::Isometry3d& ours, const Eigen::Isometry3d& theirs, const std::string& what) {
  EXPECT_LT((ours.translation() - theirs.translation()).norm(), 1e-6) << what;
  EXPECT_LT((ours.linear() - theirs.linear()).norm(), 1e-9) << what;
}

}  // namespace

TEST(Model, LinkOffsetsEqualTheUrdf) {
  const auto& m = theModel();
  using namespace model;
  EXPECT_NEAR(mm(m.joint("HeadYaw")).z(), NECK_OFFSET_Z, 1e-9);
  for (const char* side : {"L", "R"}) {
    const double s = side[0] == 'L' ? 1 : -1;
    const std::string S(side);
    EXPECT_TRUE(mm(m.joint(S + "HipYawPitch")).isApprox(Eigen::Vector3d(0, s * HIP_OFFSET_Y, -HIP_OFFSET_Z)));
    EXPECT_TRUE(mm(m.joint(S + "KneePitch")).isApprox(Eigen::Vector3d(0, 0, -THIGH_LENGTH)));
    EXPECT_TRUE(mm(m.joint(S + "AnklePitch")).isApprox(Eigen::Vector3d(0, 0, -TIBIA_LENGTH)));
    EXPECT_TRUE(mm(m.joint(S + "Leg_effector_fixedjoint")).isApprox(Eigen::Vector3d(0, 0, -FOOT_HEIGHT)));
    EXPECT_TRUE(mm(m.joint(S + "ShoulderPitch"))
                    .isApprox(Eigen::Vector3d(0, s * SHOULDER_OFFSET_Y, SHOULDER_OFFSET_Z)));
    EXPECT_TRUE(mm(m.joint(S + "ElbowYaw")).isApprox(Eigen::Vector3d(UPPER_ARM_LENGTH, 0, 0)));
    EXPECT_TRUE(mm(m.joint(S + "WristYaw")).isApprox(Eigen::Vector3d(LOWER_ARM_LENGTH, 0, 0)));
    EXPECT_TRUE(mm(m.joint(S + "Hand")).isApprox(Eigen::Vector3d(HAND_OFFSET_X, 0, HAND_OFFSET_Z)));
    // §6.6.1: the hip yaw-pitch axis is tilted 45 degrees in the coronal plane.
    EXPECT_TRUE(m.joint(S + "HipYawPitch").axis.normalized().isApprox(
        Eigen::Vector3d(0, 1, -s).normalized(), 1e-6));
    // Every joint between the hip and the rest of the leg has a zero origin, no rotation.
    for (const char* j : {"HipRoll", "HipPitch", "AnkleRoll", "ShoulderRoll", "ElbowRoll"}) {
      EXPECT_EQ(m.joint(S + j).xyz.norm(), 0.0) << S + j;
      EXPECT_EQ(m.joint(S + j).rpy.norm(), 0.0) << S + j;
    }
  }
  EXPECT_EQ(m.joint("RHipYawPitch").mimic, "LHipYawPitch");
  const auto& top = m.joint("CameraTop_sensor_fixedjoint");
  const auto& bottom = m.joint("CameraBottom_sensor_fixedjoint");
  EXPECT_EQ(top.parent, "Head");
  EXPECT_EQ(bottom.parent, "Head");
  EXPECT_TRUE(mm(top).isApprox(Eigen::Vector3d(TOP_CAMERA_X, 0, TOP_CAMERA_Z)));
  EXPECT_TRUE(mm(bottom).isApprox(Eigen::Vector3d(BOTTOM_CAMERA_X, 0, BOTTOM_CAMERA_Z)));
  EXPECT_TRUE(top.rpy.isApprox(Eigen::Vector3d(0, TOP_CAMERA_PITCH, 0)) || top.rpy.norm() == 0);
  EXPECT_TRUE(bottom.rpy.isApprox(Eigen::Vector3d(0, BOTTOM_CAMERA_PITCH, 0)));
}

TEST(Model, MassesAndCentresOfMassEqualTheUrdf) {
  const auto& m = theModel();
  double modelled = 0;
  for (const auto& l : model::links) {
    const auto it = m.inertials.find(l.urdfName);
    ASSERT_NE(it, m.inertials.end()) << l.urdfName;
    EXPECT_DOUBLE_EQ(l.massKg, it->second.mass) << l.urdfName;
    EXPECT_TRUE((1000.0 * it->second.com).isApprox(Eigen::Vector3d(l.comMm[0], l.comMm[1], l.comMm[2]), 1e-9))
        << l.urdfName;
    modelled += l.massKg;
  }
  double total = 0, leftOut = 0;
  for (const auto& [name, in] : m.inertials) {
    total += in.mass;
    bool ours = false;
    for (const auto& l : model::links) ours |= name == l.urdfName;
    if (!ours) {
      EXPECT_LT(in.mass, 1e-5) << name << " is heavy but not modelled";
      leftOut += in.mass;
    }
  }
  EXPECT_NEAR(modelled + leftOut, total, 1e-12);
  EXPECT_NEAR(model::totalMassKg(), 4.836, 0.001);
}

// The lead's joint limit table (types/body.cpp) claims the URDF as its source.
TEST(Model, JointLimitsEqualTheUrdf) {
  const auto& m = theModel();
  for (std::size_t i = 0; i < body::Joints::NUM; ++i) {
    const auto& j = m.joint(std::string(body::Joints::names[i]));
    EXPECT_NEAR(body::Joints::limits[i].min, j.lower, 1e-6) << j.name;
    EXPECT_NEAR(body::Joints::limits[i].max, j.upper, 1e-6) << j.name;
  }
}

// The issue's numbers: soles at (0, +-50, -333.01), bottom camera 48.8 forward / 150.31 up.
TEST(ForwardKinematics, ZeroPoseMatchesTheModelNumbers) {
  const BodyPose p = forwardKinematics(JointAngles{});
  EXPECT_TRUE(p.soleOf(Side::Left).translation().isApprox(Eigen::Vector3d(0, 50, -333.01), 1e-12));
  EXPECT_TRUE(p.soleOf(Side::Right).translation().isApprox(Eigen::Vector3d(0, -50, -333.01), 1e-12));
  EXPECT_TRUE(p.soleOf(Side::Left).linear().isIdentity(1e-12));
  EXPECT_TRUE(p.cameraOf(Camera::Bottom).translation().isApprox(Eigen::Vector3d(48.8, 0, 150.31), 1e-12));
  EXPECT_TRUE(p.cameraOf(Camera::Top).translation().isApprox(Eigen::Vector3d(53.9, 0, 194.4), 1e-12));
  // The bottom camera looks 40 degrees down: its optical axis (x) has z = -sin(0.6981).
  EXPECT_NEAR(p.cameraOf(Camera::Bottom).linear()(2, 0), -std::sin(0.6981), 1e-12);
  EXPECT_TRUE(p.head().translation().isApprox(Eigen::Vector3d(0, 0, 126.5), 1e-12));
  EXPECT_TRUE(p.handOf(Side::Left).translation().isApprox(Eigen::Vector3d(198.55, 98, 84.1), 1e-12));
  EXPECT_TRUE(p.handOf(Side::Right).translation().isApprox(Eigen::Vector3d(198.55, -98, 84.1), 1e-12));
}

TEST(ForwardKinematics, RandomPosesAgreeWithAGenericUrdfWalk) {
  const auto& m = theModel();
  std::mt19937 rng(5);
  for (int n = 0; n < 300; ++n) {
    const JointAngles q = randomPose(rng);
    const auto names = byName(q);
    const BodyPose p = forwardKinematics(q);
    expectPose(p.soleOf(Side::Left), m.linkInTorso("l_sole", names), "l_sole");
    expectPose(p.soleOf(Side::Right), m.linkInTorso("r_sole", names), "r_sole");
    expectPose(p.handOf(Side::Left), m.linkInTorso("l_gripper", names), "l_gripper");
    expectPose(p.handOf(Side::Right), m.linkInTorso("r_gripper", names), "r_gripper");
    expectPose(p.head(), m.linkInTorso("Head", names), "Head");
    expectPose(p.cameraOf(Camera::Top), m.linkInTorso("CameraTop_frame", names), "CameraTop_frame");
    expectPose(p.cameraOf(Camera::Bottom), m.linkInTorso("CameraBottom_frame", names), "CameraBottom_frame");
    for (std::size_t i = 0; i < model::NUM_LINKS; ++i)
      expectPose(p.link[i], m.linkInTorso(model::links[i].urdfName, names), model::links[i].urdfName);
    // The single-leg and single-camera chains agree with the whole-body one.
    for (Side s : BOTH_SIDES) expectPose(soleInTorso(s, legAngles(s, q)), p.soleOf(s), "soleInTorso");
    for (Camera c : {Camera::Top, Camera::Bottom})
      expectPose(cameraInTorso(c, q[J::HeadYaw], q[J::HeadPitch]), p.cameraOf(c), "cameraInTorso");
  }
}

TEST(ForwardKinematics, CentreOfMassAgreesWithTheUrdf) {
  const auto& m = theModel();
  std::mt19937 rng(7);
  for (int n = 0; n < 100; ++n) {
    const JointAngles q = randomPose(rng);
    double total = 0;
    const Eigen::Vector3d theirs = m.centreOfMass(byName(q), &total);
    const Eigen::Vector3d ours = centreOfMass(forwardKinematics(q));
    // The URDF's 2 mg placeholders we leave out move the CoM by well under 0.01 mm.
    EXPECT_LT((ours - theirs).norm(), 0.01);
  }
  // Zero pose: a number to keep an eye on (x slightly back, z about 2 cm above the torso origin).
  const Eigen::Vector3d c = centreOfMass(forwardKinematics(JointAngles{}));
  EXPECT_NEAR(c.y(), 0, 1e-9);  // left-right symmetric
}

TEST(ForwardKinematics, CameraOffsetsTurnTheCameraAboutItsMount) {
  JointAngles q{};
  CameraMountOffsets o;
  o.bottomPitch = 0.05;
  o.topYaw = 0.03;
  const BodyPose a = forwardKinematics(q), b = forwardKinematics(q, o);
  // Positions stay, orientations turn by exactly the offset.
  EXPECT_TRUE(a.cameraOf(Camera::Bottom).translation().isApprox(b.cameraOf(Camera::Bottom).translation()));
  const Eigen::AngleAxisd db(a.cameraOf(Camera::Bottom).linear().transpose() * b.cameraOf(Camera::Bottom).linear());
  EXPECT_NEAR(db.angle(), 0.05, 1e-12);
  EXPECT_TRUE(db.axis().isApprox(Eigen::Vector3d::UnitY(), 1e-9));
  const Eigen::AngleAxisd dt(a.cameraOf(Camera::Top).linear().transpose() * b.cameraOf(Camera::Top).linear());
  EXPECT_NEAR(dt.angle(), 0.03, 1e-12);
  EXPECT_TRUE(dt.axis().isApprox(Eigen::Vector3d::UnitZ(), 1e-9));
  // Positive pitch looks further down.
  EXPECT_LT(b.cameraOf(Camera::Bottom).linear()(2, 0), a.cameraOf(Camera::Bottom).linear()(2, 0));
}
