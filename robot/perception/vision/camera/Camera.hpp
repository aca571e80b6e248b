// The Camera seam (§1.3.2, architecture "Camera = Nao (V4L2) | Sim | Replay"): the next YUV422
// frame of the selected camera, its size, its timestamp and which camera took it. NaoCamera
// reads the Nao's cameras through V4L2; a simulator's SimCamera and a replay implement the
// same two calls.
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>

#include "perception/kinematics/CameraIntrinsics.hpp"
#include "perception/vision/VisionTypes.hpp"
#include "perception/vision/YuvImage.hpp"

namespace vision {

struct CameraFrame {
  const std::uint8_t* yuyv = nullptr;  // width x height YUYV, rows packed (2 * width bytes)
  int width = 0, height = 0;           // pixels
  std::int64_t timestampUs = 0;        // robot's monotonic clock (utils/time.hpp)
  kinematics::Camera which = kinematics::Camera::Top;
  // Set instead of the pixels by a camera that delivers detections (the simulator's perfect
  // perception, SimCamera.hpp): Perception uses them in place of running vision on a frame.
  // Valid until the next read().
  const VisionFrame* detections = nullptr;

  YuvImage image() const {
    YuvImage im;
    im.data = yuyv;
    im.width = width;
    im.height = height;
    im.strideBytes = 2 * width;
    im.rowStep = 1;
    im.timestampUs = timestampUs;
    im.camera = which;
    return im;
  }
};

struct CameraError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

class Camera {
 public:
  virtual ~Camera() = default;
  // Blocks until the selected camera's next frame (at most ~1 s, then CameraError). The
  // frame's pixels stay valid until the next read().
  virtual CameraFrame read() = 0;
  // Which camera read() delivers from now on.
  virtual void select(kinematics::Camera which) = 0;
  // One V4L2 control (a V4L2_CID_* id and its value) for camera `which`, asked from another
  // thread (the Off-Nao camera command, issue 18): "" when taken (set before a coming frame),
  // else why not. Only the Nao's cameras have controls; the others say what they are.
  virtual std::string setControl(kinematics::Camera which, std::uint32_t id, std::int32_t value) {
    (void)which;
    (void)id;
    (void)value;
    return "this camera has no V4L2 controls";
  }
  // Whether setControl() can take a control at all (a refusal is then the driver's).
  virtual bool hasControls() const { return false; }
};

}  // namespace vision
