#include "perception/vision/camera/SimCameraControls.hpp"

#include <linux/videodev2.h>

#include <algorithm>
#include <cmath>

namespace vision {

namespace {
struct Range {
  std::uint32_t id;
  const char* name;
  int lo, hi;
  int SimCameraControls::Values::*field;
};
// Off-Nao's ranges for the Nao V3 camera (utils/offnao/CameraTuning.cpp).
constexpr Range kRanges[] = {
    {V4L2_CID_EXPOSURE, "exposure", 0, 510, &SimCameraControls::Values::exposure},
    {V4L2_CID_GAIN, "gain", 0, 255, &SimCameraControls::Values::gain},
    {V4L2_CID_BRIGHTNESS, "brightness", 0, 255, &SimCameraControls::Values::brightness},
    {V4L2_CID_CONTRAST, "contrast", 0, 127, &SimCameraControls::Values::contrast},
    {V4L2_CID_SATURATION, "saturation", 0, 255, &SimCameraControls::Values::saturation},
    {V4L2_CID_RED_BALANCE, "redbalance", 0, 255, &SimCameraControls::Values::redBalance},
    {V4L2_CID_BLUE_BALANCE, "bluebalance", 0, 255, &SimCameraControls::Values::blueBalance}};

std::uint8_t clamp8(double x) { return static_cast<std::uint8_t>(std::clamp(std::lround(x), 0L, 255L)); }
}  // namespace

std::string SimCameraControls::set(std::uint32_t id, std::int32_t value) {
  if (id == V4L2_CID_EXPOSURE_AUTO || id == V4L2_CID_AUTO_WHITE_BALANCE) {
    if (id == V4L2_CID_EXPOSURE_AUTO ? value == V4L2_EXPOSURE_MANUAL : value == 0) return "";
    return "the simulated camera has no automatic exposure or white balance (only 0, off, as runswift runs)";
  }
  for (const Range& r : kRanges) {
    if (r.id != id) continue;
    if (value < r.lo || value > r.hi)
      return std::string("the simulated camera's ") + r.name + " is " + std::to_string(r.lo) + ".." + std::to_string(r.hi) +
             ", not " + std::to_string(value);
    std::lock_guard<std::mutex> lock(mutex_);
    values_.*(r.field) = value;
    generation_.fetch_add(1, std::memory_order_release);
    return "";
  }
  return "the simulated camera models exposure, gain, brightness, contrast, saturation and the red and blue "
         "balance only (a scaling of the rendered pixels, SimCameraControls.hpp), not control " + std::to_string(id);
}

SimCameraControls::Values SimCameraControls::values() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return values_;
}

void SimCameraControls::rebuild(const Values& v) {
  identity_ = v == Values{};
  const double light = (v.exposure / 250.0) * (v.gain / 64.0);
  for (int i = 0; i < 256; ++i) {
    const auto k = static_cast<std::size_t>(i);
    y_[k] = clamp8(128 + (i * light - 128) * v.contrast / 64.0 + (v.brightness - 128));
    const double c = 128 + (i - 128) * v.saturation / 128.0;
    u_[k] = clamp8(c + (v.blueBalance - 128) / 4.0);
    v_[k] = clamp8(c + (v.redBalance - 128) / 4.0);
  }
}

bool SimCameraControls::apply(std::uint8_t* yuyv, std::size_t bytes) {
  const std::uint64_t g = generation_.load(std::memory_order_acquire);
  if (g != built_) {
    rebuild(values());
    built_ = g;
  }
  if (identity_ || !yuyv) return false;
  for (std::size_t i = 0; i + 3 < bytes; i += 4) {  // Y0 U Y1 V
    yuyv[i] = y_[yuyv[i]];
    yuyv[i + 1] = u_[yuyv[i + 1]];
    yuyv[i + 2] = y_[yuyv[i + 2]];
    yuyv[i + 3] = v_[yuyv[i + 3]];
  }
  return true;
}

}  // namespace vision
