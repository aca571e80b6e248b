// Centre of pressure from the foot sensors (§6.2.1 Fig 6.3, §6.8.1 step 6): the FSRs are four
// point pressure detectors per foot, so the CoP integral becomes the weighted sum
//     p = sum(f_i r_i) / sum(f_i).
// Per foot it is given in that foot's sole frame; for both feet in the robot-relative frame
// (Appendix A.2: origin midway between the feet, x forward, y left), where the coronal
// component is negative while the robot stands on its right foot and positive on its left —
// the sign FastWalk's zero-crossing synchronisation reads (§6.8.4).
#pragma once

#include "motion/sensors/FootGeometry.hpp"
#include "types/SensorValues.hpp"

namespace motion_sensors {

// Below this a foot is treated as carrying nothing: the FSRs read a few grams of noise, and a
// CoP from noise would jump around the pads.
inline constexpr float MIN_FOOT_WEIGHT_KG = 0.05f;

struct FootPressure {
  float weightKg = 0;  // sum of the four FSRs
  Point2 cop;          // mm in the sole frame; (0, 0) when not in contact
  bool contact = false;  // weightKg >= MIN_FOOT_WEIGHT_KG
};

// Where each sole is in the robot-relative frame (mm); the default is the nominal stance.
struct FeetPlacement {
  Point2 left{0, NOMINAL_FOOT_Y_MM};
  Point2 right{0, -NOMINAL_FOOT_Y_MM};
};

struct CentreOfPressure {
  FootPressure left, right;
  float totalKg = 0;
  Point2 cop;          // mm, robot-relative frame; (0, 0) when nothing is on the ground
  bool valid = false;  // totalKg >= MIN_FOOT_WEIGHT_KG
};

FootPressure footPressure(const SensorValues& s, Foot foot);
CentreOfPressure centreOfPressure(const SensorValues& s, const FeetPlacement& feet = {});

}  // namespace motion_sensors
