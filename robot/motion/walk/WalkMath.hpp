// The interpolation shapes of the walks and kicks.
#pragma once

#include <algorithm>
#include <cmath>

namespace walk {

inline constexpr double PI = 3.14159265358979323846;

// §6.7 moveSin (Fig 6.9): from start to finish over `period`, accelerating and decelerating
// gently: start + (finish - start)(1 - cos(pi t / period))/2, clamped outside [0, period].
inline double moveSin(double start, double finish, double t, double period) {
  if (period <= 0 || t >= period) return finish;
  if (t <= 0) return start;
  return start + (finish - start) * (1 - std::cos(PI * t / period)) / 2;
}

// §6.8.2: two parabolas back to back — the largest constant acceleration to half-way, the
// same deceleration to a stop — as a 0..1 fraction of the move for progress u in 0..1.
inline double parabolicStep(double u) {
  u = std::clamp(u, 0.0, 1.0);
  return u < 0.5 ? 2 * u * u : 1 - 2 * (1 - u) * (1 - u);
}

// A lift that rises and falls back over progress u in 0..1 and lands with zero velocity
// ("replace the foot gently", §6.8.2): (1 - cos(2 pi u))/2, peak 1 at u = 0.5.
inline double liftShape(double u) {
  if (u <= 0 || u >= 1) return 0;
  return (1 - std::cos(2 * PI * u)) / 2;
}

// Moves `current` towards `target` by at most `up` when moving away from zero and `down` when
// moving towards it (FastWalk accelerates and decelerates at different rates, §6.8.5).
inline double approach(double current, double target, double up, double down) {
  const double d = target - current;
  const bool away = (current >= 0 && d > 0) || (current <= 0 && d < 0);
  const double step = away ? up : down;
  return current + std::clamp(d, -step, step);
}

}  // namespace walk
