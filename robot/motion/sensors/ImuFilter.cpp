#include "motion/sensors/ImuFilter.hpp"

namespace motion_sensors {

namespace S = body::Sensors;

ImuFilter::ImuFilter(const ImuFilterConfig& c)
    : ax_(LowPass::fromCutoff(c.accCutoffHz)),
      ay_(LowPass::fromCutoff(c.accCutoffHz)),
      az_(LowPass::fromCutoff(c.accCutoffHz)),
      gx_(LowPass::fromCutoff(c.gyroCutoffHz)),
      gy_(LowPass::fromCutoff(c.gyroCutoffHz)) {}

const ImuReading& ImuFilter::update(const SensorValues& s) {
  out_.accX = ax_.update(s.sensors[S::InertialAccX]);
  out_.accY = ay_.update(s.sensors[S::InertialAccY]);
  out_.accZ = az_.update(s.sensors[S::InertialAccZ]);
  out_.gyrX = gx_.update(s.sensors[S::InertialGyrX]);
  out_.gyrY = gy_.update(s.sensors[S::InertialGyrY]);
  out_.angleX = s.sensors[S::InertialAngleX];
  out_.angleY = s.sensors[S::InertialAngleY];
  return out_;
}

void ImuFilter::reset() {
  for (LowPass* f : {&ax_, &ay_, &az_, &gx_, &gy_}) f->reset();
  out_ = {};
}

}  // namespace motion_sensors
