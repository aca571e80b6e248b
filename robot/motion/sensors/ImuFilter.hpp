// The inertial sensors, filtered (§6.14: "it would have been beneficial to do some filtering of
// these in Motion"). The accelerometer is low-passed to drop the impacts of footfalls (a
// 100 Hz sample of a heel strike reads several g), the gyroscope likewise; the torso angles
// come from Aldebaran's own IMU filter and pass through. Units as SensorValues: m/s^2, rad/s,
// rad; the accelerometer keeps the Nao's sign (standing still reads accZ = -9.81).
#pragma once

#include "motion/sensors/LowPass.hpp"
#include "types/SensorValues.hpp"

namespace motion_sensors {

struct ImuFilterConfig {
  float accCutoffHz = 5.0f;
  float gyroCutoffHz = 10.0f;
};

struct ImuReading {
  float accX = 0, accY = 0, accZ = 0;  // m/s^2
  float gyrX = 0, gyrY = 0;            // rad/s
  float angleX = 0, angleY = 0;        // rad: torso roll about x (+ lifts the left side), pitch about y (+ forward)
};

class ImuFilter {
 public:
  explicit ImuFilter(const ImuFilterConfig& c = {});
  const ImuReading& update(const SensorValues& s);
  const ImuReading& value() const { return out_; }
  void reset();

 private:
  LowPass ax_, ay_, az_, gx_, gy_;
  ImuReading out_;
};

}  // namespace motion_sensors
