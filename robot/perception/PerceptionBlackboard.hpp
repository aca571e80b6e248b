// The perception section's payload (written by Perception every cycle): where the body and
// cameras are (§4.3) and what vision saw in the newest frame (§4.8-4.15), robot-relative.
// Plain data on the header-only type targets (rs_perception_types), so a reader sees vision's
// and kinematics' types without linking their code.
#pragma once

#include <cstdint>

#include "perception/kinematics/RobotGeometry.hpp"
#include "perception/vision/VisionTypes.hpp"

struct PerceptionBlackboard {
  kinematics::RobotGeometry geometry{};
  vision::VisionFrame vision{};
  std::uint64_t cycles = 0;
  std::uint64_t frames = 0;  // camera frames processed
};
