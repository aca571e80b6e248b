// Offscreen rendering of MuJoCo cameras with OSMesa (software GL, no display, no EGL), and
// the optional camera realism: pixel noise, blur while the head turns, a rolling shutter,
// brightness and white-balance drift.
#pragma once

#include <cstdint>
#include <memory>
#include <random>
#include <vector>

#include "SimConfig.hpp"
#include "YuvFrame.hpp"

struct mjModel_;
struct mjData_;

namespace sim {

// A rolling shutter's skew on an RGB image rendered at the frame's middle instant (issue 16): row
// y is read (y - (h-1)/2) / (h-1) * readout seconds from then, when a camera turning at
// (right, up) rad/s about its own axes saw the scene shifted by f * rate * t pixels, down and
// right (positive rates: looking up and turning left). Rows and columns from outside the image
// repeat its edge. `tmp` is scratch.
void rollingShutter(std::vector<std::uint8_t>& rgb, std::vector<std::uint8_t>& tmp, int width, int height,
                    double focalPx, double rateRight, double rateUp, double readoutS);

class CameraRenderer {
 public:
  // Creates the GL context and uploads the model's assets. Throws std::runtime_error if
  // OSMesa or MuJoCo's renderer cannot start.
  CameraRenderer(const mjModel_* m, const CameraConfig& config);
  ~CameraRenderer();
  CameraRenderer(const CameraRenderer&) = delete;
  CameraRenderer& operator=(const CameraRenderer&) = delete;

  // Renders camera `camId` as RGB, top row first (width*height*3).
  void renderRgb(const mjModel_* m, mjData_* d, int camId, std::vector<std::uint8_t>& rgb);
  // renderRgb, the configured effects, and YUYV.
  YuvFrame render(const mjModel_* m, mjData_* d, int camId, std::int64_t timestampUs);

 private:
  struct Gl;
  void applyEffects(const mjModel_* m, mjData_* d, int camId, std::vector<std::uint8_t>& rgb);
  void applyYuvEffects(std::vector<std::uint8_t>& yuyv);

  CameraConfig config_;
  std::unique_ptr<Gl> gl_;
  std::vector<std::uint8_t> flipped_, rgb_, scratch_;
  std::mt19937 rng_;
  double gain_ = 1.0, uOffset_ = 0, vOffset_ = 0;
};

}  // namespace sim
