// The Camera seam's Replay (architecture: "Camera = Nao (V4L2) | Sim | Replay"; issue 18): a
// recording's camera frames in their turn (ReplaySource.hpp), with their recorded stamps and
// cameras. select() cannot change what was recorded; the frames say which camera they are from.
#pragma once

#include <functional>
#include <memory>

#include "perception/vision/camera/Camera.hpp"
#include "recording/ReplaySource.hpp"

namespace recording {

class ReplayCamera final : public vision::Camera {
 public:
  // `stopRequested`: asked while waiting for a turn (the thread watcher's stop).
  ReplayCamera(std::shared_ptr<ReplaySource> source, std::function<bool()> stopRequested)
      : source_(std::move(source)), stop_(std::move(stopRequested)) {}

  // After the last frame (or a stop) a CameraError: the watcher takes it as the tick giving way
  // to the shutdown that the end of the replay asks for.
  vision::CameraFrame read() override {
    std::optional<CameraRecord> r = source_->nextFrame(stop_);
    if (!r) throw vision::CameraError("replay " + source_->path() + ": no more frames");
    current_ = std::move(*r);
    vision::CameraFrame f;
    f.yuyv = current_.yuyv.data();
    f.width = current_.width;
    f.height = current_.height;
    f.timestampUs = current_.timestampUs;
    f.which = current_.which;
    return f;
  }
  void select(kinematics::Camera) override {}
  std::string setControl(kinematics::Camera, std::uint32_t, std::int32_t) override {
    return "the camera is a replay of " + source_->path() + ": its frames are recorded pixels, no control changes them";
  }

 private:
  std::shared_ptr<ReplaySource> source_;
  std::function<bool()> stop_;
  CameraRecord current_;
};

}  // namespace recording
