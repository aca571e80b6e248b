// The Nao's cameras through Video4Linux2 (§1.3.2): YUYV 640x480 at 30 fps, 4 mmap'd buffers
// ([C] NUM_FRAME_BUFFERS 4, CAMERA_FRAMERATE 30), the CameraSettings applied as V4L2 controls.
// One device node per camera (top and bottom); a node is opened on first use. Every failure
// throws CameraError naming the device, the step and the errno text.
#pragma once

#include <array>
#include <memory>
#include <string>

#include "perception/vision/camera/Camera.hpp"
#include "perception/vision/camera/CameraSettings.hpp"

namespace vision {

class NaoCamera : public Camera {
 public:
  NaoCamera(std::string topDevice, std::string bottomDevice, const CameraSettings& settings,
            int width = 640, int height = 480, int fps = 30);
  ~NaoCamera() override;
  NaoCamera(const NaoCamera&) = delete;
  NaoCamera& operator=(const NaoCamera&) = delete;

  CameraFrame read() override;
  void select(kinematics::Camera which) override;

 private:
  struct Device;
  Device& device(kinematics::Camera which);

  std::array<std::string, 2> paths_;
  std::array<std::unique_ptr<Device>, 2> devices_;
  CameraSettings settings_;
  int width_, height_, fps_;
  kinematics::Camera selected_ = kinematics::Camera::Top;
};

}  // namespace vision
