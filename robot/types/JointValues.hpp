// What motion asks of the joints each 10 ms cycle: an angle and a stiffness per joint.
// Trivially copyable so it can cross the shared-memory block as it is.
#pragma once

#include <array>

#include "types/body.hpp"

struct JointValues {
  std::array<float, body::Joints::NUM> angles{};       // rad
  std::array<float, body::Joints::NUM> stiffnesses{};  // 0 (limp) .. 1; < 0 leaves it unchanged
};
