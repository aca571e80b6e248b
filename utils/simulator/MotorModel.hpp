// The Nao's joint motors as the DCM drives them (§6.3, §6.12): a position servo whose
// stiffness scales both its gains and its torque limit, a target that slews no faster than
// the motor's maximum velocity, a current drawn in proportion to torque, and a first-order
// thermal model heated by that current, so hard work warms the joints (§6.12 reads the
// temperatures; libagent warns when they run hot).
#pragma once

#include "SimConfig.hpp"

namespace sim {

struct ServoGains {
  double kp = 0;      // N m/rad
  double kd = 0;      // N m s/rad
  double maxTorque = 0;  // N m
};

// Stiffness 0..1 scales gains and torque limit together, as the DCM's Hardness scales the
// motor's current limit: at 0 the joint is limp. Values outside 0..1 are clamped.
ServoGains scaledGains(double kp, double kd, double effort, double stiffness);

// Moves `setpoint` towards `target` by at most maxVelocity * dt: the motor cannot follow a
// target faster than its no-load speed (URDF velocity limit).
double slew(double setpoint, double target, double maxVelocity, double dt);

// Issue 16: the torque a DC motor can give at joint speed `omega` (rad/s). Its current limit
// caps it at `limit` (the stall torque scaled by stiffness and temperature); its supply
// voltage caps it on the line from `stall` at rest to zero at `noLoadSpeed` (the URDF velocity
// limit: Aldebaran's no-load speed) when driving, and the back-EMF helps when braking:
//   lower = max(-limit, -stall (1 + omega / noLoadSpeed)), upper = min(limit, stall (1 - omega / noLoadSpeed)).
// So a joint cannot be driven faster than its no-load speed, and near it the servo is weak.
struct TorqueRange {
  double lower = 0, upper = 0;  // N m
};
TorqueRange torqueSpeedRange(double limit, double stall, double omega, double noLoadSpeed);

// Issue 16: backlash as a dead band: the servo feels no error within +-band/2 of its target
// (the gears' play), and the error beyond it less the half band.
double deadBand(double error, double band);

// Issue 16: a V3 joint encoder's reading: the angle rounded to one of 2^bits steps per turn
// (bits 0: exact).
double quantiseAngle(double angle, int bits);

// The fraction of its torque a motor at this temperature may still produce: 1 up to
// currentLimitTemperature, falling linearly to 0 at currentCutoffTemperature (§3.1.1).
double thermalTorqueLimit(double temperature, const MotorConfig& m);

// Current (A) a motor with this stall torque draws to produce `torque`.
double motorCurrent(double torque, double effort, const MotorConfig& m);

// One joint's winding temperature: C dT/dt = R_w I^2 - (T - T_ambient) / R_th.
class ThermalModel {
 public:
  explicit ThermalModel(const MotorConfig& m) : m_(m), temperature_(m.ambientTemperature) {}
  void step(double current, double dt);  // A, s
  double temperature() const { return temperature_; }  // deg C
  void setTemperature(double t) { temperature_ = t; }
  // Where the temperature settles at a constant current.
  double steadyState(double current) const;

 private:
  MotorConfig m_;
  double temperature_;
};

// The battery: charge falls with the current drawn (A h), the pack current reads negative
// while discharging, as the DCM reports it.
class BatteryModel {
 public:
  explicit BatteryModel(const PowerConfig& p) : p_(p), charge_(p.initialCharge) {}
  void step(double motorCurrents, double dt);  // sum of joint currents (A), s
  double charge() const { return charge_; }    // 0..1
  double current() const { return current_; }  // A, negative discharging

 private:
  PowerConfig p_;
  double charge_;
  double current_ = 0;
};

}  // namespace sim
