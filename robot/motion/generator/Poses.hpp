// Named whole-body poses used by several generators.
#pragma once

#include <array>

#include "types/JointValues.hpp"

namespace poses {

// §6.3.1: STAND, the common transition pose: knees bent 60 degrees, hip and ankle pitch -30,
// arms hanging (shoulder pitch 90); the 2010 stand.pos example line in radians.
std::array<float, body::Joints::NUM> stand();

// Clamp every angle into its joint's range.
void clampToLimits(std::array<float, body::Joints::NUM>& angles);

}  // namespace poses
