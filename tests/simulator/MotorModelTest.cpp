#include <gtest/gtest.h>

#include "MotorModel.hpp"

TEST(MotorModel, StiffnessScalesGainsAndTorqueLimit) {
  const sim::ServoGains full = sim::scaledGains(40, 0.8, 3.0, 1.0);
  EXPECT_DOUBLE_EQ(full.kp, 40);
  EXPECT_DOUBLE_EQ(full.maxTorque, 3.0);
  const sim::ServoGains half = sim::scaledGains(40, 0.8, 3.0, 0.5);
  EXPECT_DOUBLE_EQ(half.kp, 20);
  EXPECT_DOUBLE_EQ(half.kd, 0.4);
  EXPECT_DOUBLE_EQ(half.maxTorque, 1.5);
  const sim::ServoGains limp = sim::scaledGains(40, 0.8, 3.0, 0.0);
  EXPECT_EQ(limp.kp, 0);
  EXPECT_EQ(limp.maxTorque, 0);
  EXPECT_DOUBLE_EQ(sim::scaledGains(40, 0.8, 3.0, 7).kp, 40);  // clamped
}

TEST(MotorModel, TargetsSlewAtMaximumVelocity) {
  EXPECT_DOUBLE_EQ(sim::slew(0, 1, 5, 0.002), 0.01);
  EXPECT_DOUBLE_EQ(sim::slew(0, -1, 5, 0.002), -0.01);
  EXPECT_DOUBLE_EQ(sim::slew(0.995, 1, 5, 0.002), 1);
}

TEST(MotorModel, CurrentFollowsTorque) {
  sim::MotorConfig m;
  EXPECT_DOUBLE_EQ(sim::motorCurrent(3.0, 3.0, m), m.stallCurrent);
  EXPECT_DOUBLE_EQ(sim::motorCurrent(-1.5, 3.0, m), m.stallCurrent / 2);
  EXPECT_EQ(sim::motorCurrent(0, 3.0, m), 0);
}

TEST(MotorModel, HardWorkHeatsAJointAndRestCoolsIt) {
  sim::MotorConfig m;
  sim::ThermalModel t(m);
  EXPECT_DOUBLE_EQ(t.temperature(), m.ambientTemperature);
  for (int i = 0; i < 6000; ++i) t.step(m.stallCurrent, 0.01);  // a minute at stall
  const double hot = t.temperature();
  EXPECT_GT(hot, m.ambientTemperature + 10);
  EXPECT_LT(hot, t.steadyState(m.stallCurrent));
  // The closed-form step: one 60 s step lands where 6000 steps of 10 ms did.
  sim::ThermalModel once(m);
  once.step(m.stallCurrent, 60);
  EXPECT_NEAR(once.temperature(), hot, 1e-6);
  for (int i = 0; i < 300; ++i) t.step(0, 10);  // ten time constants
  EXPECT_NEAR(t.temperature(), m.ambientTemperature, 0.1);
}

TEST(MotorModel, BatteryDrainsWithCurrent) {
  sim::PowerConfig p;
  sim::BatteryModel b(p);
  b.step(1.1, 3600);  // an hour at idle (1 A) + 1.1 A of motors drains 2.1 A h
  EXPECT_NEAR(b.charge(), 0, 1e-9);
  EXPECT_DOUBLE_EQ(b.current(), -2.1);
  sim::BatteryModel c(p);
  c.step(0, 60);
  EXPECT_NEAR(c.charge(), 1 - 1.0 / 60 / 2.1, 1e-9);
}

TEST(MotorModel, HotMotorsAreCurrentLimitedFrom75Degrees) {
  sim::MotorConfig m;
  EXPECT_EQ(sim::thermalTorqueLimit(27, m), 1);
  EXPECT_EQ(sim::thermalTorqueLimit(75, m), 1);  // §3.1.1: limited from 75 °C
  EXPECT_NEAR(sim::thermalTorqueLimit(85, m), 0.5, 1e-9);
  EXPECT_EQ(sim::thermalTorqueLimit(120, m), 0);
}
