// The writer half of SimCamera (robot/perception/vision/camera/SimCamera.hpp holds the block
// layout): one shared-memory block per simulated robot, its cameras' newest frames in it (both,
// or only the one runswift selected), or in perfect perception the detections instead.
// Created (and unlinked again) by the simulator; runswift's SimCamera opens it read-only.
#pragma once

#include <cstdint>
#include <string>

#include "YuvFrame.hpp"

namespace vision {
struct VisionFrame;
namespace simcam {
struct Block;
}
}  // namespace vision

namespace sim {

class CameraFeed {
 public:
  enum class Mode { Both, Selected, Detections };  // SimCamera.hpp's block modes
  // Creates (replacing a stale one) the block `shmName` for frames of width x height.
  // Throws std::runtime_error naming the block.
  CameraFeed(std::string shmName, int width, int height, Mode mode = Mode::Both);
  ~CameraFeed();
  CameraFeed(const CameraFeed&) = delete;
  CameraFeed& operator=(const CameraFeed&) = delete;

  // Publishes `frame` as camera 0 (top) or 1 (bottom) and wakes the readers.
  void publish(int camera, const YuvFrame& frame);
  // Perfect perception: one frame time's detections (frame.camera says for which camera).
  void publishDetections(const vision::VisionFrame& frame, std::int64_t timestampUs);
  // The camera the reader selected last: 0 top, 1 bottom (0 until it says).
  int selected() const;
  Mode mode() const { return mode_; }
  const std::string& name() const { return name_; }
  std::uint64_t published() const { return published_; }

 private:
  std::string name_;
  vision::simcam::Block* block_ = nullptr;
  std::uint64_t published_ = 0;
  Mode mode_ = Mode::Both;
};

}  // namespace sim
