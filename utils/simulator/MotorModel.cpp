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
