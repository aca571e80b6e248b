// The torso's roll and pitch over the ground from the legs and the inertial unit together
// (kinematics.torso=fused, issue 13). Measured against the simulator's true camera (realistic
// profile, utils/localisation/README.md): the legs' tilt (§4.3, the support foot flat) misses a
// part of the torso's sway (the foot rolls, the joints give), a degree and a half at p95 of
// camera pitch; the IMU's filtered angles follow the sway but wander by degrees over a second
// or two (their own filter pulls them towards an accelerometer that feels the walk). So the
// IMU's quick changes are kept and its slow drift is taken out: the difference IMU - legs is
// low-passed (time constant kinematics.imu_blend_s) and subtracted from the IMU:
//   tilt = imu - lowpass(imu - legs).
// A long time constant is the IMU alone, zero is the legs alone. Plain state, one per stage.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>

namespace kinematics {

class TorsoTiltFilter {
 public:
  explicit TorsoTiltFilter(double timeConstantS = 0.1) : tau_(timeConstantS) {}

  // {roll, pitch} (rad) at time tUs from the IMU's and the legs' {roll, pitch}. A non-finite
  // IMU reading gives the legs' and leaves the state alone; time going backwards restarts.
  std::array<float, 2> update(std::int64_t tUs, const std::array<float, 2>& imu, const std::array<float, 2>& legs) {
    if (!std::isfinite(imu[0]) || !std::isfinite(imu[1])) return legs;
    std::array<float, 2> out{};
    const bool restart = !started_ || tUs < lastUs_;
    const double dt = restart ? 0 : static_cast<double>(tUs - lastUs_) * 1e-6;
    const double k = tau_ > 0 ? std::min(1.0, dt / tau_) : 1.0;
    for (int i = 0; i < 2; ++i) {
      const double diff = static_cast<double>(imu[i]) - legs[i];
      offset_[i] = restart ? diff : offset_[i] + k * (diff - offset_[i]);
      out[i] = static_cast<float>(imu[i] - offset_[i]);
    }
    if (tau_ <= 0) out = legs;
    started_ = true;
    lastUs_ = tUs;
    return out;
  }

 private:
  double tau_;
  bool started_ = false;
  std::int64_t lastUs_ = 0;
  std::array<double, 2> offset_{};  // lowpass(imu - legs), rad
};

}  // namespace kinematics
