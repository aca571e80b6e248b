// The Nao's cameras through Video4Linux2 (§1.3.2): YUYV 640x480 at 30 fps, 4 mmap'd buffers
// ([C] NUM_FRAME_BUFFERS 4, CAMERA_FRAMERATE 30), the CameraSettings applied as V4L2 controls.
// One device node per camera (top and bottom); a node is opened on first use. Every failure
// throws CameraError naming the device, the step and the errno text.
#pragma once

#include <array>
#include <memory>
#include <condition_variable>
#include <map>
#include <mutex>
#include <string>
#include <vector>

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
  // From any thread but Perception's (the Off-Nao camera command): queued and set on the device
  // by the next read() on Perception's thread (so V4L2's ioctls never race the capture), which
  // the caller waits for, at most 200 ms (Perception never waits for it). A control the driver
  // refuses comes back as the refusal (the device, the control, errno's text); one not set
  // within the 200 ms (that camera not open yet, or no frame) stays queued and counts as taken.
  std::string setControl(kinematics::Camera which, std::uint32_t id, std::int32_t value) override;
  bool hasControls() const override { return true; }

 private:
  struct Device;
  struct Pending {
    kinematics::Camera which;
    std::uint32_t id;
    std::int32_t value;
    std::uint64_t seq;
  };
  Device& device(kinematics::Camera which);
  void applyPending();
  std::mutex pendingMutex_;
  std::condition_variable applied_;
  std::vector<Pending> pending_;
  std::map<std::uint64_t, std::string> results_;  // seq -> "" (set) or the driver's refusal
  std::uint64_t nextSeq_ = 0;

  std::array<std::string, 2> paths_;
  std::array<std::unique_ptr<Device>, 2> devices_;
  CameraSettings settings_;
  int width_, height_, fps_;
  kinematics::Camera selected_ = kinematics::Camera::Top;
};

}  // namespace vision
