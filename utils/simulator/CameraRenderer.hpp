// Offscreen rendering of MuJoCo cameras with OSMesa (software GL, no display, no EGL), and
// the optional camera realism: pixel noise, blur while the head turns, brightness and
// white-balance drift.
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
