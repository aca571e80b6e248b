#include "CameraTuning.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace offnao::tool {

double imageEntropy(const std::uint8_t* yuyv, int width, int height) {
  if (!yuyv || width <= 0 || height <= 0) return 0;
  std::array<std::array<std::uint32_t, 256>, 3> h{};
  const std::size_t words = static_cast<std::size_t>(width) * static_cast<std::size_t>(height) / 2;
  for (std::size_t i = 0; i < words; ++i) {
    const std::uint8_t* p = yuyv + 4 * i;  // Y0 U Y1 V
    ++h[0][p[0]];
    ++h[0][p[2]];
    ++h[1][p[1]];
    ++h[2][p[3]];
  }
  double e = 0;
  for (const auto& channel : h) {
    double n = 0;
    for (auto c : channel) n += c;
    for (auto c : channel)
      if (c) {
        const double p = c / n;
        e -= p * std::log2(p);
      }
  }
  return e;
}

std::vector<CameraControl> defaultCameraControls() {
  // The Nao V3's camera through V4L2 (the 2010 settings tab's sliders), named as the stream's
  // "camera" command names them (CameraSettings' fields in lower case).
  return {{"exposure", 0, 510, 32, 250}, {"gain", 0, 255, 16, 64},     {"brightness", 0, 255, 16, 128},
          {"contrast", 0, 127, 8, 64},   {"saturation", 0, 255, 16, 128}, {"hue", -22, 22, 4, 0},
          {"redbalance", 0, 255, 16, 128}, {"bluebalance", 0, 255, 16, 128}};
}

HillClimb::HillClimb(std::vector<CameraControl> controls, int maxTrials)
    : best_(controls), candidate_(std::move(controls)), maxTrials_(maxTrials) {
  for (const auto& c : best_) steps_.push_back(std::max(1, c.step));
  if (best_.empty()) done_ = true;
}

void HillClimb::report(double entropy) {
  if (done_) return;
  ++trials_;
  if (!started_) {
    started_ = true;
    bestEntropy_ = entropy;
    control_ = 0;
    direction_ = +1;
    propose();
    return;
  }
  if (entropy > bestEntropy_) {
    bestEntropy_ = entropy;
    best_ = candidate_;
    improvedThisRound_ = true;
  }
  // Next (control, direction).
  if (direction_ > 0) {
    direction_ = -1;
  } else {
    direction_ = +1;
    ++control_;
  }
  propose();
}

void HillClimb::propose() {
  while (!done_) {
    if (trials_ >= maxTrials_) {
      done_ = true;
      break;
    }
    if (control_ >= best_.size()) {  // a round is over
      if (!improvedThisRound_) {
        bool allOne = true;
        for (int& s : steps_) {
          allOne = allOne && s == 1;
          s = std::max(1, s / 2);
        }
        if (allOne) {
          done_ = true;
          break;
        }
      }
      improvedThisRound_ = false;
      control_ = 0;
      direction_ = +1;
    }
    candidate_ = best_;
    CameraControl& c = candidate_[control_];
    const int v = std::clamp(c.value + direction_ * steps_[control_], c.min, c.max);
    if (v != c.value) {
      c.value = v;
      return;
    }
    if (direction_ > 0) {
      direction_ = -1;
    } else {
      direction_ = +1;
      ++control_;
    }
  }
  candidate_ = best_;
}

}  // namespace offnao::tool
