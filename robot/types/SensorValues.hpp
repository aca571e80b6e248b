// One DCM cycle's sensor readings (§6.12-6.15), as libagent copies them out of ALMemory.
// Units: rad, rad/s, m/s^2, kg (FSR), degrees Celsius, A, m (sonar). Trivially copyable.
#pragma once

#include <array>

#include "types/body.hpp"

struct SensorValues {
  std::array<float, body::Joints::NUM> jointAngles{};        // rad, measured
  std::array<float, body::Joints::NUM> jointStiffnesses{};   // 0..1, as the DCM reports them
  std::array<float, body::Joints::NUM> jointTemperatures{};  // deg C
  std::array<float, body::Joints::NUM> jointCurrents{};      // A
  std::array<float, body::Sensors::NUM> sensors{};           // see body::Sensors
  std::array<float, body::Sonar::NUM> sonar{};               // m, see body::Sonar

  float totalFootWeight() const {  // kg on both feet
    float w = 0;
    for (std::size_t i = body::Sensors::LFootFsrFrontLeft; i <= body::Sensors::RFootFsrRearRight; ++i)
      w += sensors[i];
    return w;
  }
};
