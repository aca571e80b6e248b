#include "MotorModel.hpp"

#include <algorithm>
#include <cmath>

namespace sim {

ServoGains scaledGains(double kp, double kd, double effort, double stiffness) {
  const double s = std::clamp(stiffness, 0.0, 1.0);
  return {kp * s, kd * s, effort * s};
}

double slew(double setpoint, double target, double maxVelocity, double dt) {
  const double step = maxVelocity * dt;
  return setpoint + std::clamp(target - setpoint, -step, step);
}

TorqueRange torqueSpeedRange(double limit, double stall, double omega, double noLoadSpeed) {
  const double r = noLoadSpeed > 0 ? omega / noLoadSpeed : 0;
  TorqueRange t{std::max(-limit, -stall * (1 + r)), std::min(limit, stall * (1 - r))};
  // Beyond twice the no-load speed the two lines cross; the motor then brakes at its limit.
  if (t.upper < t.lower) t.upper = t.lower = omega > 0 ? t.lower : t.upper;
  return t;
}

double deadBand(double error, double band) {
  const double half = band / 2;
  return error > half ? error - half : error < -half ? error + half : 0;
}

double quantiseAngle(double angle, int bits) {
  if (bits <= 0) return angle;
  const double step = 2 * M_PI / static_cast<double>(1L << bits);
  return std::round(angle / step) * step;
}

double thermalTorqueLimit(double temperature, const MotorConfig& m) {
  return std::clamp((m.currentCutoffTemperature - temperature) / (m.currentCutoffTemperature - m.currentLimitTemperature),
                    0.0, 1.0);
}

double motorCurrent(double torque, double effort, const MotorConfig& m) {
  return effort > 0 ? std::fabs(torque) / effort * m.stallCurrent : 0;
}

void ThermalModel::step(double current, double dt) {
  // The exact solution for a current held over dt, so a 10 ms step and a 1 s step agree.
  const double target = steadyState(current);
  const double tau = m_.thermalResistance * m_.thermalCapacity;
  temperature_ = target + (temperature_ - target) * std::exp(-dt / tau);
}

double ThermalModel::steadyState(double current) const {
  return m_.ambientTemperature + m_.thermalResistance * m_.windingResistance * current * current;
}

void BatteryModel::step(double motorCurrents, double dt) {
  current_ = -(p_.idleCurrent + motorCurrents);
  charge_ = std::max(0.0, charge_ + current_ * dt / (p_.capacity * 3600.0));
}

}  // namespace sim
