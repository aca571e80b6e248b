// The writer half of SimCamera (robot/perception/vision/camera/SimCamera.hpp holds the block
// layout): one shared-memory block per simulated robot, both cameras' newest frames in it.
// Created (and unlinked again) by the simulator; runswift's SimCamera opens it read-only.
#pragma once

#include <string>

#include "YuvFrame.hpp"

namespace vision::simcam {
struct Block;
}

namespace sim {

class CameraFeed {
 public:
  // Creates (replacing a stale one) the block `shmName` for frames of width x height.
  // Throws std::runtime_error naming the block.
  CameraFeed(std::string shmName, int width, int height);
  ~CameraFeed();
  CameraFeed(const CameraFeed&) = delete;
  CameraFeed& operator=(const CameraFeed&) = delete;

  // Publishes `frame` as camera 0 (top) or 1 (bottom) and wakes the readers.
  void publish(int camera, const YuvFrame& frame);
  const std::string& name() const { return name_; }
  std::uint64_t published() const { return published_; }

 private:
  std::string name_;
  vision::simcam::Block* block_ = nullptr;
  std::uint64_t published_ = 0;
};

}  // namespace sim
