// The sensors that need geometry rather than MuJoCo's sensor list: the four FSRs per foot
// (§6.14) from the sole's contact forces, and the sonar echoes (§6.15) from ray hits.
#pragma once

#include <array>
#include <vector>

namespace sim {

// Where a foot's four FSRs sit in the foot frame (m): the front pair at frontX, the rear pair
// at rearX, the left pair at leftY, the right pair at rightY.
struct FsrLayout {
  double frontX = 0, rearX = 0, leftY = 0, rightY = 0;
};

// Shares a contact force (N, along the sole's normal) at (x, y) in the foot frame among the
// FSRs in body::Sensors order (front-left, front-right, rear-left, rear-right), bilinearly
// between the four pads, so the four sum to the force and their centre of pressure is the
// contact's (clamped to the pads' rectangle).
std::array<double, 4> shareAmongFsrs(const FsrLayout& layout, double x, double y, double force);

// Issue 16: an FSR pad's reading (kg) from the load it carries: real pads differ in gain and
// offset (Aldebaran ships them uncalibrated; the spreads are the simulator's estimates, see
// SensorConfig), and never read below zero.
inline double fsrReading(double trueKg, double gain, double offsetKg) {
  const double v = trueKg * gain + offsetKg;
  return v > 0 ? v : 0;
}

// The 2010 sonar report (§6.15) from the distances (m) at which the rays of one sensor's cone
// hit something: hits within 5 cm of each other are one echo at the nearest of them; echoes
// come nearest first, at most `echoes` of them; anything nearer than minRange reads minRange;
// hits beyond maxRange are not heard, and a missing echo reads maxRange.
std::vector<float> sonarEchoes(std::vector<double> hits, std::size_t echoes, float minRange, float maxRange);

}  // namespace sim
