// Issue 4's sensor tests: the FSR total when standing equals the robot's weight within 10%,
// the accelerometer reads gravity at rest, and the other 100 Hz sensors behave as the
// report describes them (§6.12-6.15).
#include <gtest/gtest.h>

#include "SimTestWorld.hpp"

namespace S = body::Sensors;
namespace J = body::Joints;
namespace Sn = body::Sonar;

TEST(Sensors, FeetCarryTheRobotsWeight) {
  sim::SimWorld w(simtest::config(), {simtest::standingAt(0, 0, 0)});
  EXPECT_NEAR(w.robotMass(0), 4.84, 0.05);
  simtest::hold(w, 0, sim::standPose(1.0f), 2.0);
  const SensorValues& s = w.sensors(0);
  EXPECT_NEAR(s.totalFootWeight(), w.robotMass(0), 0.1 * w.robotMass(0));
  double left = 0, right = 0;
  for (int k = 0; k < 4; ++k) {
    left += s.sensors[S::LFootFsrFrontLeft + k];
    right += s.sensors[S::RFootFsrFrontLeft + k];
  }
  // Symmetric stance: each foot carries about half, and every pad some of it.
  EXPECT_NEAR(left, right, 0.2 * (left + right));
  for (int k = 0; k < 8; ++k) EXPECT_GT(s.sensors[S::LFootFsrFrontLeft + k], 0.05) << k;
}

TEST(Sensors, LeaningShiftsTheWeightToThatSide) {
  sim::SimWorld w(simtest::config(), {simtest::standingAt(0, 0, 0)});
  JointValues lean = sim::standPose(1.0f);
  // Roll both hips and ankles so the torso moves over the left foot.
  lean.angles[J::LHipRoll] = lean.angles[J::RHipRoll] = -0.12f;
  lean.angles[J::LAnkleRoll] = lean.angles[J::RAnkleRoll] = 0.12f;
  simtest::hold(w, 0, lean, 2.0);
  ASSERT_FALSE(w.fallen(0));
  const SensorValues& s = w.sensors(0);
  double left = 0, right = 0;
  for (int k = 0; k < 4; ++k) {
    left += s.sensors[S::LFootFsrFrontLeft + k];
    right += s.sensors[S::RFootFsrFrontLeft + k];
  }
  EXPECT_GT(left, 1.5 * right);
}

TEST(Sensors, AccelerometerReadsGravityAtRest) {
  sim::SimWorld w(simtest::config(), {simtest::standingAt(0, 0, 0)});
  simtest::hold(w, 0, sim::standPose(1.0f), 2.0);
  const SensorValues& s = w.sensors(0);
  const double ax = s.sensors[S::InertialAccX], ay = s.sensors[S::InertialAccY], az = s.sensors[S::InertialAccZ];
  EXPECT_NEAR(std::sqrt(ax * ax + ay * ay + az * az), 9.81, 0.1);
  EXPECT_NEAR(az, -9.81, 0.1);  // the Nao's sign: -g on z standing upright
  // The tilt the accelerometer sees is the torso angle the IMU reports.
  EXPECT_NEAR(std::atan2(ax, -az), s.sensors[S::InertialAngleY], 0.01);
  EXPECT_NEAR(s.sensors[S::InertialGyrX], 0, 0.01);
  EXPECT_NEAR(s.sensors[S::InertialGyrY], 0, 0.01);
}

TEST(Sensors, GyroscopeAndAngleFollowAFall) {
  sim::SimWorld w(simtest::config(), {simtest::standingAt(0, 0, 0)});
  simtest::hold(w, 0, sim::standPose(1.0f), 0.5);
  w.push(0, {0, 4.0, 0});  // to the robot's left: it rolls left, negative... or positive roll
  double peakGyrX = 0;
  for (int c = 0; c < 150; ++c) {
    w.command(0, sim::standPose(1.0f));
    w.step10ms();
    peakGyrX = std::max(peakGyrX, std::fabs(static_cast<double>(w.sensors(0).sensors[S::InertialGyrX])));
  }
  EXPECT_TRUE(w.fallen(0));
  EXPECT_GT(peakGyrX, 1.0);  // rad/s while toppling sideways
  EXPECT_GT(std::fabs(w.sensors(0).sensors[S::InertialAngleX]), 1.0);  // lying on its side
}

TEST(Sensors, SonarHearsARobotInFrontAndFailsAsReported) {
  // Two robots face each other 0.8 m apart (torso to torso).
  sim::SimWorld w(simtest::config(),
                  {simtest::standingAt(0, 0, 0), simtest::standingAt(800, 0, M_PI, sim::Team::Blue)});
  simtest::hold(w, 0, sim::standPose(1.0f), 0.5);
  const SensorValues& s = w.sensors(0);
  for (Sn::Side side : {Sn::Left, Sn::Right}) {
    const float first = s.sonar[Sn::index(side, 0)];
    EXPECT_GT(first, 0.55f) << side;  // the other robot's chest is about 0.7 m from the sensor
    EXPECT_LT(first, 0.80f) << side;
  }
  // Alone on the field, nothing within range.
  sim::SimWorld alone(simtest::config(), {simtest::standingAt(0, 0, 0)});
  simtest::hold(alone, 0, sim::standPose(1.0f), 0.2);
  for (std::size_t e = 0; e < Sn::NUM; ++e) EXPECT_FLOAT_EQ(alone.sensors(0).sonar[e], Sn::MAX_RANGE) << e;
  // §6.15's failure: stuck at 0.02 m until fixed.
  alone.setSonarFailed(0, true);
  simtest::hold(alone, 0, sim::standPose(1.0f), 0.2);
  for (std::size_t e = 0; e < Sn::NUM; ++e) EXPECT_FLOAT_EQ(alone.sensors(0).sonar[e], Sn::ERROR_VALUE);
}

TEST(Sensors, ButtonsCanBePressedAndReleased) {
  sim::SimWorld w(simtest::config(), {simtest::standingAt(0, 0, 0)});
  EXPECT_EQ(w.sensors(0).sensors[S::ChestBoardButton], 0);
  w.pressButton(0, sim::Button::Chest, 0.1);
  w.step10ms();
  EXPECT_EQ(w.sensors(0).sensors[S::ChestBoardButton], 1);
  for (int c = 0; c < 12; ++c) w.step10ms();
  EXPECT_EQ(w.sensors(0).sensors[S::ChestBoardButton], 0);
  w.setButton(0, sim::Button::LeftFootLeft, true);
  simtest::hold(w, 0, sim::standPose(1.0f), 0.5);
  EXPECT_EQ(w.sensors(0).sensors[S::LFootBumperLeft], 1);
  EXPECT_EQ(w.sensors(0).sensors[S::RFootBumperRight], 0);
  w.setButton(0, sim::Button::LeftFootLeft, false);
  w.step10ms();
  EXPECT_EQ(w.sensors(0).sensors[S::LFootBumperLeft], 0);
}

TEST(Sensors, LoadedJointsDrawCurrentHeatUpAndDrainTheBattery) {
  sim::SimWorld w(simtest::config(), {simtest::standingAt(0, 0, 0)});
  simtest::hold(w, 0, sim::standPose(1.0f), 30.0);
  const SensorValues& s = w.sensors(0);
  const float ambient = w.config().motor.ambientTemperature;
  // The bent knees carry the body; the head yaw carries nothing.
  EXPECT_GT(s.jointCurrents[J::LKneePitch], 0.1f);
  EXPECT_LT(s.jointCurrents[J::HeadYaw], 0.05f);
  EXPECT_GT(s.jointTemperatures[J::LKneePitch], ambient + 0.01f);
  EXPECT_GT(s.jointTemperatures[J::LKneePitch], s.jointTemperatures[J::HeadYaw]);
  EXPECT_LT(s.sensors[S::BatteryCharge], 1.0f);
  EXPECT_LT(s.sensors[S::BatteryCurrent], -1.0f);  // idle draw plus the motors
}

TEST(Sensors, OverheatedKneesCannotHoldTheRobotUp) {
  // §3.1.1: the current is limited from 75 °C; at the cut-off the knees give way.
  sim::SimWorld w(simtest::config(), {simtest::standingAt(0, 0, 0)});
  simtest::hold(w, 0, sim::standPose(1.0f), 0.5);
  const double height = w.torsoHeight(0);
  w.setJointTemperature(0, J::LKneePitch, 94.5);
  w.setJointTemperature(0, J::RKneePitch, 94.5);
  EXPECT_NEAR(w.sensors(0).jointTemperatures[J::LKneePitch], 94.5, 1e-3);
  simtest::hold(w, 0, sim::standPose(1.0f), 2.0);
  EXPECT_LT(w.torsoHeight(0), height - 0.05);  // sagged or fallen
}
