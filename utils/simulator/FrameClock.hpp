// When each camera frame is due: frames at a fixed rate on the simulation clock (§3.2 [C]
// CAMERA_FRAMERATE 30), in integer microseconds so they never drift.
#pragma once

#include <cmath>
#include <cstdint>
#include <stdexcept>

namespace sim {

class FrameClock {
 public:
  explicit FrameClock(double fps) {
    if (!(fps > 0)) throw std::invalid_argument("frame rate must be > 0");
    fps_ = fps;
  }
  // True once for every frame period that has begun by `nowUs`; a call that finds several
  // periods passed (a slow caller) counts one and skips to the latest.
  bool due(std::int64_t nowUs) {
    if (nowUs < nextUs_) return false;
    const auto n = static_cast<std::int64_t>(std::floor(nowUs * fps_ / 1e6)) + 1;
    nextUs_ = static_cast<std::int64_t>(std::ceil(n * 1e6 / fps_));
    return true;
  }

 private:
  double fps_;
  std::int64_t nextUs_ = 0;
};

}  // namespace sim
