#include "perception/localisation/ObstacleFilter.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "types/Coords.hpp"

namespace loc {

namespace {
constexpr float PROCESS_VAR_MM2 = 30 * 30;  // per cycle: other robots walk too
}

void ObstacleFilter::predict(const Odometry& d) {
  const bool ok = std::isfinite(d.forward) && std::isfinite(d.left) && std::isfinite(d.turn);
  int k = 0;
  for (int i = 0; i < n_; ++i) {
    Obstacle o = obs_[static_cast<std::size_t>(i)];
    if (ok) {
      const float x = o.x - d.forward, y = o.y - d.left, c = std::cos(-d.turn), s = std::sin(-d.turn);
      o.x = x * c - y * s;
      o.y = x * s + y * c;
    }
    o.var += PROCESS_VAR_MM2;
    if (++o.lostCount > cfg_.obstacleMaxLost) continue;
    obs_[static_cast<std::size_t>(k++)] = o;
  }
  n_ = k;
}

bool ObstacleFilter::observe(float distance, float heading, float varD, ObstacleType type, bool sonar) {
  if (!std::isfinite(distance) || !std::isfinite(heading) || !std::isfinite(varD) || distance <= 0 ||
      distance > 12000 || varD < 0)
    return false;
  const float x = distance * std::cos(heading), y = distance * std::sin(heading);
  int best = -1;
  float bestD = std::numeric_limits<float>::max();
  for (int i = 0; i < n_; ++i) {
    const Obstacle& o = obs_[static_cast<std::size_t>(i)];
    const float dh = std::abs(units::normaliseAngle(std::atan2(o.y, o.x) - heading));
    const float dd = std::abs(std::hypot(o.x, o.y) - distance);
    if (dh > units::deg2rad(cfg_.obstacleHeadingDeg) || dd > cfg_.obstacleDistFrac * distance + 200) continue;
    const float score = std::hypot(o.x - x, o.y - y);
    if (score < bestD) bestD = score, best = i;
  }
  const float r = std::max(varD, 100.0f * 100.0f);
  if (best < 0) {
    if (n_ == LocalisationState::MAX_OBSTACLES) {
      // Full: replace the one lost longest.
      best = static_cast<int>(std::max_element(obs_.begin(), obs_.end(), [](const Obstacle& a, const Obstacle& b) {
                                return a.lostCount < b.lostCount;
                              }) - obs_.begin());
    } else {
      best = n_++;
    }
    obs_[static_cast<std::size_t>(best)] = {x, y, r, 0, 1, type, sonar};
    return true;
  }
  Obstacle& o = obs_[static_cast<std::size_t>(best)];
  const float k = o.var / (o.var + r);
  o.x += k * (x - o.x);
  o.y += k * (y - o.y);
  o.var *= 1 - k;
  o.lostCount = 0;
  ++o.seenCount;
  o.fromSonar = sonar;
  if (type != ObstacleType::Unknown) o.type = type;  // sonar does not know the colour
  return true;
}

void ObstacleFilter::publish(LocalisationState& out) const {
  out.numObstacles = n_;
  out.obstacles = obs_;
}

}  // namespace loc
