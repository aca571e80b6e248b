// Scripted sensor values for the DCM host, one change per line:
//
//   # comment
//   <cycle> <key> <value>                 from <cycle> on, <key> reads <value>
//   <cycle> <key> <value> ramp <cycles>   from <cycle>, move linearly to <value> over <cycles>
//
// <key> is a body::Sensors name (ChestBoardButton, LFootBumperLeft, BatteryCharge, ...),
// angle.<Joint>, temperature.<Joint>, current.<Joint> (Aldebaran joint names, e.g.
// temperature.LKneePitch) or sonar.Left<echo> / sonar.Right<echo> (echo 0..9).
// Lines may come in any order; bad lines are errors naming the file and line.
#pragma once

#include <cstdint>
#include <istream>
#include <string>
#include <vector>

#include "types/SensorValues.hpp"

namespace dcmhost {

class SensorScript {
 public:
  // Throws std::runtime_error "<source>:<line>: <what is wrong>".
  static SensorScript parse(std::istream& in, const std::string& source);
  static SensorScript load(const std::string& path);

  // Applies every change due at `cycle` (ramps in progress included) to `s`.
  void apply(std::uint64_t cycle, SensorValues& s);
  std::uint64_t lastCycle() const;  // when the last change ends
  std::size_t size() const { return steps_.size(); }

 private:
  struct Step {
    std::uint64_t cycle;
    float* (*slot)(SensorValues&, std::size_t);
    std::size_t index;
    float value;
    std::uint64_t rampCycles;  // 0: a step
    float from = 0;            // captured when the ramp starts
  };
  std::vector<Step> steps_;
};

}  // namespace dcmhost
