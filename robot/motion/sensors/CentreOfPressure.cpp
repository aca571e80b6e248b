#include "motion/sensors/CentreOfPressure.hpp"

#include <algorithm>

namespace motion_sensors {

FootPressure footPressure(const SensorValues& s, Foot foot) {
  const std::size_t first =
      foot == Foot::Left ? body::Sensors::LFootFsrFrontLeft : body::Sensors::RFootFsrFrontLeft;
  const auto& pos = fsrPositions(foot);
  FootPressure p;
  float sx = 0, sy = 0;
  for (std::size_t i = 0; i < 4; ++i) {
    // A negative reading is sensor offset, not a pull on the sole.
    const float f = std::max(0.0f, s.sensors[first + i]);
    p.weightKg += f;
    sx += f * pos[i].x;
    sy += f * pos[i].y;
  }
  p.contact = p.weightKg >= MIN_FOOT_WEIGHT_KG;
  if (p.contact) p.cop = {sx / p.weightKg, sy / p.weightKg};
  return p;
}

CentreOfPressure centreOfPressure(const SensorValues& s, const FeetPlacement& feet) {
  CentreOfPressure c;
  c.left = footPressure(s, Foot::Left);
  c.right = footPressure(s, Foot::Right);
  c.totalKg = c.left.weightKg + c.right.weightKg;
  c.valid = c.totalKg >= MIN_FOOT_WEIGHT_KG;
  if (!c.valid) return c;
  // Each foot's sensors, moved into the robot frame, weighted by what they carry. The soles
  // are taken as parallel to the robot frame: a turning step yaws them by at most a few
  // degrees, which moves the CoP by well under a millimetre.
  const float wl = c.left.contact ? c.left.weightKg : 0.0f;
  const float wr = c.right.contact ? c.right.weightKg : 0.0f;
  const float w = wl + wr;
  if (w <= 0) {  // both feet below the per-foot threshold but together above it
    c.cop = {(feet.left.x + feet.right.x) / 2, (feet.left.y + feet.right.y) / 2};
    return c;
  }
  c.cop.x = (wl * (feet.left.x + c.left.cop.x) + wr * (feet.right.x + c.right.cop.x)) / w;
  c.cop.y = (wl * (feet.left.y + c.left.cop.y) + wr * (feet.right.y + c.right.cop.y)) / w;
  return c;
}

}  // namespace motion_sensors
