// Motion's newest joint-angle readings with their DCM stamps (issue 13). A camera frame shows
// the world at its capture time, but Perception runs on it up to tens of milliseconds later,
// when the head may have turned a few degrees more (the ball skill's scan turns it at up to
// 1.7 rad/s, §7.5.2): the kinematic chain of §4.3 must use the angles at the frame's time, or
// every landmark and the ball move sideways with the head's speed. Motion pushes every DCM
// cycle; Perception looks a frame's time up. Plain data, header-only (types/ includes only
// types/).
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

#include "types/body.hpp"

struct JointSample {
  std::int64_t timestampUs = 0;  // the sensor frame's DCM stamp
  std::array<float, body::Joints::NUM> angles{};
  // The inertial unit's torso roll and pitch (InertialAngleX/Y, rad) of the same frame: the
  // kinematics stage may tilt the torso by them instead of standing it on a flat support foot.
  float torsoRoll = 0, torsoPitch = 0;
};

struct JointHistory {
  // 160 ms at the DCM's 100 Hz: a frame's time plus the sensor delay lies in it even when
  // Perception runs a few frames late.
  static constexpr std::size_t kSize = 16;
  std::array<JointSample, kSize> samples{};
  std::uint64_t pushed = 0;  // samples ever pushed; the newest is at (pushed - 1) % kSize

  void push(std::int64_t timestampUs, const std::array<float, body::Joints::NUM>& angles, float torsoRoll = 0,
            float torsoPitch = 0) {
    JointSample& s = samples[pushed % kSize];
    s.timestampUs = timestampUs;
    s.angles = angles;
    s.torsoRoll = torsoRoll;
    s.torsoPitch = torsoPitch;
    ++pushed;
  }

  std::size_t size() const { return pushed < kSize ? static_cast<std::size_t>(pushed) : kSize; }
  // i = 0 the newest, size() - 1 the oldest held.
  const JointSample& newest(std::size_t i = 0) const { return samples[(pushed - 1 - i) % kSize]; }

  // The angles at time t: linear between the two samples around it, the oldest or the newest
  // held beyond the ends (a frame from before the history, or from the future of the newest
  // sensor frame). Returns the stamp of the sample that bounds t from above (t itself when it
  // lies inside), or 0 with `out` untouched when the history is empty.
  std::int64_t at(std::int64_t t, std::array<float, body::Joints::NUM>& out) const {
    float roll = 0, pitch = 0;
    return at(t, out, roll, pitch);
  }
  // The same with the torso's roll and pitch (interpolated alike).
  std::int64_t at(std::int64_t t, std::array<float, body::Joints::NUM>& out, float& torsoRoll,
                  float& torsoPitch) const {
    const std::size_t n = size();
    if (n == 0) return 0;
    const JointSample& top = newest();
    if (t >= top.timestampUs) {
      out = top.angles;
      torsoRoll = top.torsoRoll;
      torsoPitch = top.torsoPitch;
      return top.timestampUs;
    }
    for (std::size_t i = 1; i < n; ++i) {
      const JointSample& older = newest(i);
      if (older.timestampUs > t) continue;
      const JointSample& newer = newest(i - 1);
      const double span = static_cast<double>(newer.timestampUs - older.timestampUs);
      const float w = span > 0 ? static_cast<float>((t - older.timestampUs) / span) : 1.0f;
      for (std::size_t j = 0; j < out.size(); ++j) out[j] = older.angles[j] + w * (newer.angles[j] - older.angles[j]);
      torsoRoll = older.torsoRoll + w * (newer.torsoRoll - older.torsoRoll);
      torsoPitch = older.torsoPitch + w * (newer.torsoPitch - older.torsoPitch);
      return t;
    }
    const JointSample& oldest = newest(n - 1);  // older than all we hold
    out = oldest.angles;
    torsoRoll = oldest.torsoRoll;
    torsoPitch = oldest.torsoPitch;
    return oldest.timestampUs;
  }
};
