// The Graph tab's scrolling plots (§3.2.2: accelerometers, foot sensors, torso tilt, sonar,
// battery charge and current): a fixed-length ring of samples per channel, and the channels a
// sensor frame gives.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "motion/touch/Touch.hpp"

namespace offnao::tool {

class PlotBuffer {
 public:
  explicit PlotBuffer(std::size_t capacity = 600) : data_(capacity) {}
  void push(std::int64_t us, float value);
  std::size_t size() const { return size_; }
  std::size_t capacity() const { return data_.size(); }
  // Oldest first: i = 0 is the oldest kept sample.
  float value(std::size_t i) const { return data_[(head_ + data_.size() - size_ + i) % data_.size()].value; }
  std::int64_t us(std::size_t i) const { return data_[(head_ + data_.size() - size_ + i) % data_.size()].us; }
  float min() const;
  float max() const;
  void clear() { size_ = head_ = 0; }

 private:
  struct Sample {
    std::int64_t us = 0;
    float value = 0;
  };
  std::vector<Sample> data_;
  std::size_t head_ = 0, size_ = 0;  // head_: where the next sample goes
};

// A group of channels drawn in one plot.
struct PlotGroup {
  std::string title, unit;
  std::vector<std::string> names;
  std::vector<PlotBuffer> buffers;
};

// The Graph tab's plots, in order: accelerometers (x, y, z), foot sensors (left and right foot
// totals), torso tilt (roll, pitch), sonar (left and right first echo), battery (charge, current).
std::vector<PlotGroup> sensorPlotGroups(std::size_t capacity = 600);
// Appends one sensor frame to those groups.
void pushSensors(std::vector<PlotGroup>& groups, const TouchFrame& f);

}  // namespace offnao::tool
