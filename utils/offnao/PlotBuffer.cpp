#include "PlotBuffer.hpp"

#include <algorithm>
#include <limits>

namespace offnao::tool {

void PlotBuffer::push(std::int64_t us, float value) {
  if (data_.empty()) return;
  data_[head_] = {us, value};
  head_ = (head_ + 1) % data_.size();
  size_ = std::min(size_ + 1, data_.size());
}

float PlotBuffer::min() const {
  float m = std::numeric_limits<float>::infinity();
  for (std::size_t i = 0; i < size_; ++i) m = std::min(m, value(i));
  return size_ ? m : 0;
}

float PlotBuffer::max() const {
  float m = -std::numeric_limits<float>::infinity();
  for (std::size_t i = 0; i < size_; ++i) m = std::max(m, value(i));
  return size_ ? m : 0;
}

std::vector<PlotGroup> sensorPlotGroups(std::size_t capacity) {
  std::vector<PlotGroup> g = {
      {"Accelerometers", "m/s^2", {"x", "y", "z"}, {}},
      {"Foot sensors", "kg", {"left", "right"}, {}},
      {"Torso tilt", "rad", {"roll", "pitch"}, {}},
      {"Sonar", "m", {"left", "right"}, {}},
      {"Battery", "charge 0..1, current A", {"charge", "current"}, {}},
  };
  for (auto& p : g) p.buffers.assign(p.names.size(), PlotBuffer(capacity));
  return g;
}

void pushSensors(std::vector<PlotGroup>& groups, const TouchFrame& f) {
  using namespace body::Sensors;
  const auto& s = f.sensors.sensors;
  const float left = s[LFootFsrFrontLeft] + s[LFootFsrFrontRight] + s[LFootFsrRearLeft] + s[LFootFsrRearRight];
  const float right = s[RFootFsrFrontLeft] + s[RFootFsrFrontRight] + s[RFootFsrRearLeft] + s[RFootFsrRearRight];
  const std::vector<std::vector<float>> values = {
      {s[InertialAccX], s[InertialAccY], s[InertialAccZ]},
      {left, right},
      {s[InertialAngleX], s[InertialAngleY]},
      {f.sensors.sonar[body::Sonar::index(body::Sonar::Left, 0)], f.sensors.sonar[body::Sonar::index(body::Sonar::Right, 0)]},
      {s[BatteryCharge], s[BatteryCurrent]},
  };
  for (std::size_t i = 0; i < groups.size() && i < values.size(); ++i)
    for (std::size_t k = 0; k < groups[i].buffers.size() && k < values[i].size(); ++k)
      groups[i].buffers[k].push(f.timestamp, values[i][k]);
}

}  // namespace offnao::tool
