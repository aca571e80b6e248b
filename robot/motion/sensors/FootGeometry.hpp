// Where the Nao's foot sensors sit (§6.14: four FSRs per foot). Positions are in the sole
// frame (the point on the sole under the ankle, x forward, y left), mm, from Aldebaran's
// V3.2 model (../shared/models/nao_v32.urdf, the [LR]Foot/FSR/* fixed joints on the ankle
// links; the sole is 45.11 mm under the ankle and shares its orientation). Order is
// body::Sensors': front-left, front-right, rear-left, rear-right.
#pragma once

#include <array>

namespace motion_sensors {

enum class Foot { Left, Right };

struct Point2 {
  float x = 0;  // mm forward
  float y = 0;  // mm left
};

inline constexpr std::array<Point2, 4> LEFT_FSR_MM = {{
    {70.25f, 29.9f}, {70.25f, -23.1f}, {-30.25f, 29.9f}, {-29.65f, -19.1f}}};
inline constexpr std::array<Point2, 4> RIGHT_FSR_MM = {{
    {70.25f, 23.1f}, {70.25f, -29.9f}, {-30.25f, 19.1f}, {-29.65f, -29.9f}}};

inline constexpr const std::array<Point2, 4>& fsrPositions(Foot f) {
  return f == Foot::Left ? LEFT_FSR_MM : RIGHT_FSR_MM;
}

// The soles of a robot standing with its legs straight down from the hips (URDF hip offset:
// 50 mm either side of the torso's centre line). The robot-relative frame of Appendix A.2 has
// its origin midway between them.
inline constexpr float NOMINAL_FOOT_Y_MM = 50.0f;

}  // namespace motion_sensors
