// Coordinates as the report's Appendix A defines them.
//  - Field (AbsCoord): mm, origin at the field centre, +x towards the opponent goal, +y left,
//    heading in rad anticlockwise from +x, in (-pi, pi] (the report uses -pi, not pi).
//  - Robot-relative (RRCoord): polar about the point on the ground midway between the feet,
//    distance in mm, heading in rad (0 straight ahead, + to the left).
#pragma once

#include <array>
#include <cmath>

struct AbsCoord {
  float x = 0;      // mm
  float y = 0;      // mm
  float theta = 0;  // rad
  // Covariance of (x, y, theta), row-major: mm^2, mm*rad, rad^2.
  std::array<float, 9> var{};
};

struct RRCoord {
  float distance = 0;     // mm
  float heading = 0;      // rad
  float orientation = 0;  // rad: the object's own facing, where it has one
  std::array<float, 4> var{};  // covariance of (distance, heading): mm^2, mm*rad, rad^2

  float x() const { return distance * std::cos(heading); }  // mm forward
  float y() const { return distance * std::sin(heading); }  // mm left
};

namespace units {
inline constexpr float PI = 3.14159265358979323846f;
constexpr float deg2rad(float deg) { return deg * PI / 180.0f; }
constexpr float rad2deg(float rad) { return rad * 180.0f / PI; }
// Normalise to (-pi, pi].
inline float normaliseAngle(float a) {
  a = std::remainder(a, 2.0f * PI);
  return a <= -PI ? a + 2.0f * PI : a;
}
}  // namespace units
