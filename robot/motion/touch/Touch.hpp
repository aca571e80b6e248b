// The input seam of the Motion thread (§6.3.2): where sensor readings come from.
// Implementations: AgentTouch (libagent's shared block, the robot and the simulator),
// NullTouch (offline, clocked at 100 Hz), and decorators such as FilteredTouch.
#pragma once

#include <cstdint>

#include "types/ButtonPresses.hpp"
#include "types/SensorValues.hpp"
#include "utils/time.hpp"

struct TouchFrame {
  SensorValues sensors{};
  ButtonPresses buttons{};
  rstime::Microseconds timestamp = 0;  // when the DCM cycle that produced it ended
  std::uint64_t sequence = 0;          // DCM cycle number
  std::uint32_t missedFrames = 0;      // frames skipped since the previous read
  bool standing = false;               // stiffness was just enabled: motion must do INITIAL
};

class Touch {
 public:
  virtual ~Touch() = default;
  // Blocks until the next DCM cycle's sensors are available and returns them: this call is
  // what clocks the Motion thread, one tick per DCM cycle. Never busy-waits.
  virtual TouchFrame read() = 0;
};
