// The simulated camera's V4L2 controls (issue 18: Off-Nao's Auto Tune, §4.16, against the
// simulator, where there is no V4L2 device). The simulator renders each frame as the camera would
// see it at its neutral settings; SimCamera then applies the controls Auto Tune turns as a pixel
// transform of that frame, so a setting changes what vision and the entropy see:
//   light  = (exposure / 250) * (gain / 64)        how much more light than the neutral settings
//   Y'     = 128 + (Y * light - 128) * contrast / 64 + (brightness - 128)
//   U', V' = 128 + (U or V - 128) * saturation / 128, then V' += (redbalance - 128) / 4,
//            U' += (bluebalance - 128) / 4          (red balance shifts V, blue balance U)
// each clamped to 0..255, so too much light burns the image out and too little darkens and
// flattens it (both lose entropy). The neutral values are Off-Nao's defaults (exposure 250,
// gain 64, brightness 128, contrast 64, saturation 128, the balances 128): with them the frame
// is the render, untouched (no copy, no cost). Hue and the automatic modes are not modelled:
// hue is refused, autoexposure/autowhitebalance only accept 0 (off, as runswift runs, §4.8).
// This is a model for testing the tuning loop end to end, not the MT9M114's response.
#pragma once

#include <array>
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <mutex>
#include <string>

namespace vision {

class SimCameraControls {
 public:
  struct Values {
    int exposure = 250, gain = 64, brightness = 128, contrast = 64, saturation = 128;
    int redBalance = 128, blueBalance = 128;
    friend bool operator==(const Values&, const Values&) = default;
  };
  // Any thread (the Off-Nao transmitter's): "" if taken, else why not (an unmodelled control or
  // a value out of its range).
  std::string set(std::uint32_t v4l2Id, std::int32_t value);
  Values values() const;
  // The reader's thread: applies the controls to a YUYV frame of `bytes` bytes in place; false
  // (nothing done) at the neutral settings.
  bool apply(std::uint8_t* yuyv, std::size_t bytes);

 private:
  void rebuild(const Values& v);
  mutable std::mutex mutex_;
  Values values_;
  std::atomic<std::uint64_t> generation_{0};
  std::uint64_t built_ = 0;  // the generation the tables are of (reader's thread only)
  bool identity_ = true;
  std::array<std::uint8_t, 256> y_{}, u_{}, v_{};
};

}  // namespace vision
