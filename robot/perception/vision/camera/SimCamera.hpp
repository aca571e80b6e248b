// The simulator's cameras through shared memory (architecture: "Camera = Nao (V4L2) | Sim |
// Replay"): utils/simulator renders each robot's cameras at 30 frames/s of simulated time
// (§3.2 [C] CAMERA_FRAMERATE 30) as YUV422 (YUYV, like the V4L2 driver) into one block per
// robot; SimCamera hands runswift the selected camera's newest frame, stamped with the
// simulation's clock (the same clock libagent stamps sensor frames with in the simulator).
//
// The block's mode (set by the simulator, issue 15):
//   Both      both cameras rendered every frame time; read() delivers the selected one's.
//   Selected  only the camera the reader selected is rendered (the Nao V3 streams one camera at
//             a time): select() writes the choice into the block, the simulator reads it at
//             each frame time. read() delivers the next frame of either stream, so a switch
//             costs no frame: the frame after a late switch still comes from the old camera,
//             as on the V3, and says so in CameraFrame::which.
//   Detections "perfect perception": no pixels at all; the simulator writes each frame time's
//             VisionFrame made from its ground truth for the selected camera (noise and dropout
//             as utils/simulator/PerfectVision.hpp), and read() returns it in
//             CameraFrame::detections. runswift reads it with vision.camera=perfect.
//
// The block layout is defined here, header-only, so the simulator (the writer) needs nothing
// else of runswift's. One writer, any number of readers. Per camera kSlots frame slots; each
// slot is a seqlock (its `sequence` is odd while being written), and `latest` is the newest
// complete frame's number (0: none yet). `published` counts every frame of any stream; readers
// block on it (a process-shared futex). The one word a reader writes is `selected`.
#pragma once

#include <linux/futex.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <array>
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <ctime>
#include <functional>
#include <string>
#include <type_traits>
#include <vector>

#include "perception/vision/VisionTypes.hpp"
#include "perception/vision/camera/Camera.hpp"
#include "perception/vision/camera/SimCameraControls.hpp"

namespace vision {

namespace simcam {

inline constexpr std::uint32_t kMagic = 0x53494d43;  // "SIMC"
inline constexpr std::uint32_t kVersion = 2;
inline constexpr int kSlots = 3;
inline constexpr int kMaxWidth = 640, kMaxHeight = 480;
inline constexpr std::size_t kMaxFrameBytes = std::size_t{kMaxWidth} * kMaxHeight * 2;

struct Slot {
  std::atomic<std::uint64_t> sequence;  // frame number written here; odd while writing
  std::atomic<std::int64_t> timestampUs;
  std::uint8_t yuyv[kMaxFrameBytes];
};

struct CameraStream {
  // Newest complete frame number, 0 before the first (low 32 bits: the futex word).
  std::atomic<std::uint32_t> latest;
  std::uint32_t pad;
  Slot slots[kSlots];
};

enum Mode : std::uint32_t { kModeBoth = 0, kModeSelected = 1, kModeDetections = 2 };

struct DetectionSlot {
  std::atomic<std::uint64_t> sequence;
  std::atomic<std::int64_t> timestampUs;
  VisionFrame frame;  // trivially copyable; frame.camera says which camera it is for
};

struct DetectionStream {
  std::atomic<std::uint32_t> latest;
  std::uint32_t pad;
  DetectionSlot slots[kSlots];
};

struct Block {
  std::uint32_t magic;
  std::uint32_t version;
  std::uint32_t width, height;  // of every frame in this block
  std::atomic<std::int32_t> writerPid;
  std::uint32_t mode;                     // Mode
  std::uint32_t visionFrameBytes;         // sizeof(VisionFrame) of the writer: layouts must agree
  std::atomic<std::uint32_t> selected;    // written by the reader: 0 top, 1 bottom
  std::atomic<std::uint32_t> published;   // every frame of any stream (the readers' futex word)
  std::uint32_t pad;
  CameraStream streams[2];  // kinematics::Camera::Top, Bottom
  DetectionStream detections;
};
static_assert(std::is_trivially_copyable_v<VisionFrame>);

// Frame n (n = 1, 2, ...) of a stream lives in slot n % kSlots and is complete when that slot's
// sequence reads 2 n.
inline Slot& slotFor(CameraStream& s, std::uint32_t n) { return s.slots[n % kSlots]; }
inline DetectionSlot& slotFor(DetectionStream& s, std::uint32_t n) { return s.slots[n % kSlots]; }

inline void futexWait(std::atomic<std::uint32_t>& word, std::uint32_t expected, std::int64_t timeoutUs) {
  timespec ts{static_cast<time_t>(timeoutUs / 1'000'000), static_cast<long>(timeoutUs % 1'000'000) * 1000};
  ::syscall(SYS_futex, reinterpret_cast<std::uint32_t*>(&word), FUTEX_WAIT, expected, &ts, nullptr, 0);
}
inline void futexWakeAll(std::atomic<std::uint32_t>& word) {
  ::syscall(SYS_futex, reinterpret_cast<std::uint32_t*>(&word), FUTEX_WAKE, 0x7fffffff, nullptr, nullptr, 0);
}
static_assert(sizeof(std::atomic<std::uint32_t>) == 4 && std::atomic<std::uint32_t>::is_always_lock_free);

}  // namespace simcam

class SimCamera : public Camera {
 public:
  // Opens the simulator's block `shmName` (e.g. "/rs-sim-camera-r0"). Waits up to timeoutMs for
  // the simulator to create it (runswift may start first), then CameraError naming the block.
  // read() also gives up after timeoutMs without a new frame, whatever the block holds (a
  // corrupt block whose newest slot never carries its sequence included: issue 20).
  // `stopRequested`, if given, is asked at least every 100 ms while waiting (in the
  // constructor and in read()); when it says true, the wait ends with a CameraError saying so,
  // so a shutdown never waits for the timeout (the thread watcher takes an exception after the
  // stop as the tick giving way to it, not as a failure of the module).
  // `detections`: this reader wants the simulator's perfect-perception detections (a block in
  // Detections mode) rather than pixels; a block of the other kind is a CameraError naming both.
  explicit SimCamera(std::string shmName, int timeoutMs = 5000, std::function<bool()> stopRequested = {},
                     bool detections = false);
  ~SimCamera() override;
  SimCamera(const SimCamera&) = delete;
  SimCamera& operator=(const SimCamera&) = delete;

  // The selected camera's next frame after the one read last (the newest, if several came);
  // in Selected mode the next frame of either camera (see the top of this file); in Detections
  // mode the next detections, with no pixels.
  CameraFrame read() override;
  // Also tells the simulator (Selected and Detections modes render or detect only this one).
  void select(kinematics::Camera which) override;
  // Issue 18: the controls Auto Tune turns, as a transform of the rendered pixels
  // (SimCameraControls.hpp), per camera, from the next frame read. Perfect perception has no
  // pixels: refused.
  std::string setControl(kinematics::Camera which, std::uint32_t id, std::int32_t value) override {
    if (mode_ == simcam::kModeDetections)
      return "the camera is the simulator's perfect perception: detections, no pixels a control could change";
    return controls_[which == kinematics::Camera::Top ? 0 : 1].set(id, value);
  }
  bool hasControls() const override { return mode_ != simcam::kModeDetections; }
  SimCameraControls::Values controls(kinematics::Camera which) const {
    return controls_[which == kinematics::Camera::Top ? 0 : 1].values();
  }

  // Frames the simulator wrote after this reader opened that it never delivered (it was slower
  // than 30 Hz, or read the other camera meanwhile).
  std::uint64_t skipped() const { return skipped_; }

 private:
  void checkStop() const;
  // Takes stream k's frame newer than the last read into frame_ if there is one; torn: its
  // newest slot was being written.
  bool take(int k, CameraFrame& out, bool& torn);
  bool takeDetections(CameraFrame& out, bool& torn);

  std::string name_;
  int timeoutMs_;
  std::function<bool()> stopRequested_;
  simcam::Block* block_ = nullptr;
  std::size_t mapped_ = 0;
  kinematics::Camera selected_ = kinematics::Camera::Top;
  std::uint32_t lastRead_[2] = {0, 0};
  std::uint32_t opened_[2] = {0, 0};  // each stream's newest frame when this reader opened
  std::uint32_t lastDetections_ = 0;
  std::int64_t lastStampUs_ = -1;      // of the frame delivered last
  std::uint32_t mode_ = simcam::kModeBoth;
  std::vector<std::uint8_t> frame_;
  VisionFrame detections_{};
  std::array<SimCameraControls, 2> controls_;  // by camera
  std::uint64_t skipped_ = 0;
};

}  // namespace vision
