// §6.6.1 leg IK: FK(IK(pose)) = pose for 10,000 random reachable poses per leg within 0.1 mm and
// 0.1 mrad; unreachable poses are reported, never answered wrongly; the shared HipYawPitch.
#include <gtest/gtest.h>

#include <cstdio>

#include <cmath>
#include <random>

#include "perception/kinematics/LegIK.hpp"
#include "RecordFigure.hpp"

using namespace kinematics;
using J = body::Joints::JointCode;

namespace {

constexpr double POS_TOL_MM = 0.1;
constexpr double ROT_TOL_RAD = 1e-4;

std::array<J, 6> jointsOf(Side s) {
  if (s == Side::Left)
    return {J::LHipYawPitch, J::LHipRoll, J::LHipPitch, J::LKneePitch, J::LAnklePitch, J::LAnkleRoll};
  return {J::LHipYawPitch, J::RHipRoll, J::RHipPitch, J::RKneePitch, J::RAnklePitch, J::RAnkleRoll};
}

LegAngles randomLeg(Side s, std::mt19937& rng) {
  const auto js = jointsOf(s);
  double v[6];
  for (int i = 0; i < 6; ++i) {
    std::uniform_real_distribution<double> d(body::Joints::limits[js[i]].min, body::Joints::limits[js[i]].max);
    v[i] = d(rng);
  }
  return {v[0], v[1], v[2], v[3], v[4], v[5]};
}

double rotationError(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
  return Eigen::AngleAxisd(a.linear().transpose() * b.linear()).angle();
}

double positionError(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
  return (a.translation() - b.translation()).norm();
}

}  // namespace

TEST(LegIK, RoundTripTenThousandRandomReachablePosesPerLeg) {
  std::mt19937 rng(42);
  for (Side s : BOTH_SIDES) {
    double worstPos = 0, worstRot = 0;
    for (int n = 0; n < 10000; ++n) {
      const Eigen::Isometry3d target = soleInTorso(s, randomLeg(s, rng));
      const LegIKResult r = solveLeg(s, target);
      ASSERT_TRUE(r.ok()) << describe(s, r) << " at sample " << n;
      for (int k = 0; k < r.count; ++k) {
        const Eigen::Isometry3d reached = soleInTorso(s, r.solutions[k]);
        worstPos = std::max(worstPos, positionError(reached, target));
        worstRot = std::max(worstRot, rotationError(reached, target));
        EXPECT_TRUE(withinLimits(s, r.solutions[k]));
      }
    }
    EXPECT_LT(worstPos, POS_TOL_MM) << sideName(s);
    EXPECT_LT(worstRot, ROT_TOL_RAD) << sideName(s);
    kintest::recordFigure(std::string(sideName(s)) + "_worst_position_mm", worstPos);
    kintest::recordFigure(std::string(sideName(s)) + "_worst_rotation_rad", worstRot);
  }
}

// Random 6-D targets anywhere near the leg, most unreachable: every answer that says "ok"
// must be right; the rest must say why.
TEST(LegIK, NeverSilentlyWrong) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> pos(-260, 260), ang(-3.2, 3.2);
  int ok = 0, tooFar = 0, limits = 0, other = 0;
  for (Side s : BOTH_SIDES) {
    for (int n = 0; n < 20000; ++n) {
      Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
      t.translation() = Eigen::Vector3d(pos(rng), pos(rng), pos(rng) - 150);
      t.linear() = (Eigen::AngleAxisd(ang(rng), Eigen::Vector3d::UnitZ()) *
                    Eigen::AngleAxisd(ang(rng) / 2, Eigen::Vector3d::UnitY()) *
                    Eigen::AngleAxisd(ang(rng), Eigen::Vector3d::UnitX()))
                       .toRotationMatrix();
      const LegIKResult r = solveLeg(s, t);
      switch (r.status) {
        case IKStatus::Ok:
          ++ok;
          for (int k = 0; k < r.count; ++k) {
            const auto reached = soleInTorso(s, r.solutions[k]);
            ASSERT_LT(positionError(reached, t), POS_TOL_MM);
            ASSERT_LT(rotationError(reached, t), ROT_TOL_RAD);
            ASSERT_TRUE(withinLimits(s, r.solutions[k]));
          }
          break;
        case IKStatus::TooFar:
          ++tooFar;
          ASSERT_GT(r.hipToAnkleMm, model::THIGH_LENGTH + model::TIBIA_LENGTH - 1e-6);
          break;
        case IKStatus::OutsideJointLimits: {
          ++limits;
          // The reported solution is exact, it just breaks a limit.
          const auto reached = soleInTorso(s, r.outOfLimits);
          ASSERT_LT(positionError(reached, t), POS_TOL_MM);
          ASSERT_LT(rotationError(reached, t), ROT_TOL_RAD);
          ASSERT_FALSE(withinLimits(s, r.outOfLimits));
          ASSERT_GT(r.violationRad, 0);
          EXPECT_NE(describe(s, r).find(body::Joints::names[r.violatedJoint]), std::string::npos);
          break;
        }
        default:
          ++other;
      }
    }
  }
  // The sample really exercised every branch.
  EXPECT_GT(ok, 0);
  EXPECT_GT(tooFar, 1000);
  EXPECT_GT(limits, 1000);
}

TEST(LegIK, UnreachableTargetsSayWhy) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = Eigen::Vector3d(0, 50, -400);  // 65 mm below the straight leg
  LegIKResult r = solveLeg(Side::Left, t);
  EXPECT_EQ(r.status, IKStatus::TooFar);
  EXPECT_NE(describe(Side::Left, r).find("too far"), std::string::npos);

  t.translation() = Eigen::Vector3d(0, 50, -85 - 45.11 + 1);  // ankle 1 mm from the hip
  r = solveLeg(Side::Left, t);
  EXPECT_EQ(r.status, IKStatus::TooClose);

  // A foot upside down under the hip.
  t.translation() = Eigen::Vector3d(0, -50, -200);
  t.linear() = Eigen::AngleAxisd(3.14159, Eigen::Vector3d::UnitX()).toRotationMatrix();
  r = solveLeg(Side::Right, t);
  EXPECT_FALSE(r.ok());

  // Foot yawed 90 degrees: reachable geometrically, not within HipYawPitch's range.
  t.translation() = Eigen::Vector3d(0, 50, -300);
  t.linear() = Eigen::AngleAxisd(1.5, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  r = solveLeg(Side::Left, t);
  EXPECT_EQ(r.status, IKStatus::OutsideJointLimits) << describe(Side::Left, r);
}

// Without a turn the closed form is the report's (Eq 6.9-6.10 and the pitch sum): foot flat
// and no yaw give HipYawPitch = 0, AnkleRoll = -HipRoll, Hip + Knee + Ankle pitch = 0.
TEST(LegIK, NoTurnReducesToTheReportsClosedForm) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> fwd(-60, 60), side(-30, 30), height(-320, -280);
  for (Side s : BOTH_SIDES) {
    const double sy = s == Side::Left ? 1 : -1;
    for (int n = 0; n < 1000; ++n) {
      Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
      t.translation() = Eigen::Vector3d(fwd(rng), sy * 50 + side(rng), height(rng));
      const LegIKResult r = solveLeg(s, t);
      ASSERT_TRUE(r.ok()) << describe(s, r);
      const LegAngles& a = r.best();
      EXPECT_NEAR(a.hipYawPitch, 0, 1e-9);
      EXPECT_NEAR(a.ankleRoll, -a.hipRoll, 1e-9);
      EXPECT_NEAR(a.hipPitch + a.kneePitch + a.anklePitch, 0, 1e-9);
      EXPECT_GT(a.kneePitch, 0);  // knee bent forward
    }
  }
}

// The turning case (§6.6.1): HipYawPitch given; the ankle position and the foot flat are
// kept exactly, the yaw is whatever the shared motor gives (and is reported).
TEST(LegIK, FixedHipYawPitchKeepsAnkleAndFlatFoot) {
  std::mt19937 rng(13);
  std::uniform_real_distribution<double> fwd(-50, 50), side(-20, 20), height(-310, -260), hyp(-0.6, 0.4);
  for (Side s : BOTH_SIDES) {
    const double sy = s == Side::Left ? 1 : -1;
    for (int n = 0; n < 2000; ++n) {
      Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
      t.translation() = Eigen::Vector3d(fwd(rng), sy * 50 + side(rng), height(rng));
      const double h = hyp(rng);
      const LegIKResult r = solveLegWithHipYawPitch(s, t, h);
      ASSERT_TRUE(r.ok()) << describe(s, r);
      const LegAngles& a = r.best();
      EXPECT_DOUBLE_EQ(a.hipYawPitch, h);
      const Eigen::Isometry3d reached = soleInTorso(s, a);
      EXPECT_LT(positionError(reached, t), 1e-6);
      // Sole normal equals the target's: flat.
      EXPECT_LT((reached.linear().col(2) - t.linear().col(2)).norm(), 1e-9);
      // The yaw error is the only rotation left, and it is what was reported.
      const Eigen::Matrix3d E = t.linear().transpose() * reached.linear();
      EXPECT_NEAR(std::atan2(E(1, 0), E(0, 0)), r.yawErrorRad, 1e-12);
      EXPECT_NEAR(rotationError(reached, t), std::abs(r.yawErrorRad), 1e-6);
    }
  }
}

// Both legs with the one HipYawPitch motor: targets made by one configuration are met exactly.
TEST(LegIK, BothLegsSharedHipYawPitchRoundTrip) {
  std::mt19937 rng(17);
  double worstPos = 0, worstRot = 0;
  int maxIterations = 0, tested = 0;
  for (int n = 0; n < 10000; ++n) {
    LegAngles l = randomLeg(Side::Left, rng), r = randomLeg(Side::Right, rng);
    r.hipYawPitch = l.hipYawPitch;
    const auto tl = soleInTorso(Side::Left, l), tr = soleInTorso(Side::Right, r);
    const LegsIKResult res = solveLegs(tl, tr);
    // The preferred (knee forward) branch of each leg may not be the one sampled; those with
    // a straight-ish knee can then legitimately differ. Only judge the clearly bent knees.
    if (l.kneePitch < 0.1 || r.kneePitch < 0.1) continue;
    ++tested;
    ASSERT_TRUE(res.ok()) << describe(Side::Left, res.leg[0]) << "; " << describe(Side::Right, res.leg[1]);
    EXPECT_NEAR(res.hipYawPitch, l.hipYawPitch, 1e-6);
    for (Side s : BOTH_SIDES) {
      const auto reached = soleInTorso(s, res.leg[static_cast<int>(s)].best());
      const auto& target = s == Side::Left ? tl : tr;
      worstPos = std::max(worstPos, positionError(reached, target));
      worstRot = std::max(worstRot, rotationError(reached, target));
    }
    maxIterations = std::max(maxIterations, res.iterations);
  }
  EXPECT_GT(tested, 7000);
  EXPECT_LT(worstPos, POS_TOL_MM);
  EXPECT_LT(worstRot, ROT_TOL_RAD);
  EXPECT_LE(maxIterations, 20);
  RecordProperty("max_iterations", maxIterations);
}

// A walk-style turn: both feet flat, yawed apart by a turn; the shared motor cannot give both
// yaws exactly, so positions and flatness are exact and the yaw is split.
TEST(LegIK, BothLegsTurnSplitsTheYaw) {
  for (double turn : {0.1, 0.3, -0.2}) {
    Eigen::Isometry3d tl = Eigen::Isometry3d::Identity(), tr = Eigen::Isometry3d::Identity();
    tl.translation() = Eigen::Vector3d(10, 55, -290);
    tr.translation() = Eigen::Vector3d(-10, -55, -290);
    tl.linear() = Eigen::AngleAxisd(turn / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    tr.linear() = Eigen::AngleAxisd(-turn / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    const LegsIKResult res = solveLegs(tl, tr);
    ASSERT_TRUE(res.ok()) << describe(Side::Left, res.leg[0]);
    for (Side s : BOTH_SIDES) {
      const auto reached = soleInTorso(s, res.leg[static_cast<int>(s)].best());
      const auto& target = s == Side::Left ? tl : tr;
      EXPECT_LT(positionError(reached, target), 1e-6);
      EXPECT_LT((reached.linear().col(2) - Eigen::Vector3d::UnitZ()).norm(), 1e-9);
      // Each foot turned the right way, by a good part of what was asked.
      const double want = s == Side::Left ? turn / 2 : -turn / 2;
      const double got = want + res.leg[static_cast<int>(s)].yawErrorRad;
      EXPECT_GT(got * want, 0.5 * want * want) << "turn " << turn;
    }
    // A turn to the left (+) opens the legs with negative HipYawPitch (Aldebaran's sign).
    EXPECT_LT(res.hipYawPitch * turn, 0);
  }
}
