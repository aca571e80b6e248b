#include "perception/vision/camera/SimCamera.hpp"

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>

#include <cerrno>
#include <cstring>

#include "utils/time.hpp"

namespace vision {

namespace {
int index(kinematics::Camera c) { return c == kinematics::Camera::Top ? 0 : 1; }
}  // namespace

SimCamera::SimCamera(std::string shmName, int timeoutMs, std::function<bool()> stopRequested, bool detections)
    : name_(std::move(shmName)), timeoutMs_(timeoutMs), stopRequested_(std::move(stopRequested)) {
  if (timeoutMs_ <= 0) throw CameraError("sim camera " + name_ + ": timeout must be positive");
  // The simulator may not have created the block yet: try until the timeout.
  const rstime::Microseconds deadline = rstime::nowUs() + rstime::Microseconds{timeoutMs_} * 1000;
  int fd = -1;
  std::string why;
  while (true) {
    fd = ::shm_open(name_.c_str(), O_RDWR, 0);  // read-write: select() writes `selected`
    if (fd >= 0) {
      struct stat st {};
      if (::fstat(fd, &st) == 0 && static_cast<std::size_t>(st.st_size) >= sizeof(simcam::Block)) {
        void* p = ::mmap(nullptr, sizeof(simcam::Block), PROT_READ | PROT_WRITE, MAP_SHARED, fd, 0);
        ::close(fd);
        if (p == MAP_FAILED) throw CameraError("sim camera " + name_ + ": mmap: " + std::strerror(errno));
        auto* b = static_cast<simcam::Block*>(p);
        if (b->magic == simcam::kMagic) {
          if (b->version != simcam::kVersion || b->width == 0 || b->height == 0 ||
              b->width > simcam::kMaxWidth || b->height > simcam::kMaxHeight) {
            const std::string got = "version " + std::to_string(b->version) + ", " + std::to_string(b->width) +
                                    "x" + std::to_string(b->height);
            ::munmap(p, sizeof(simcam::Block));
            throw CameraError("sim camera " + name_ + ": not a block this runswift reads (" + got + ", want version " +
                              std::to_string(simcam::kVersion) + ")");
          }
          block_ = b;
          mapped_ = sizeof(simcam::Block);
          break;
        }
        ::munmap(p, sizeof(simcam::Block));  // created but not yet initialised
        why = "not initialised";
      } else {
        ::close(fd);
        why = "too small";
      }
    } else {
      why = std::strerror(errno);
    }
    if (rstime::nowUs() >= deadline)
      throw CameraError("sim camera " + name_ + ": no simulator block after " + std::to_string(timeoutMs_) +
                        " ms (" + why + "); is the simulator running with cameras on?");
    checkStop();
    rstime::sleepUntilUs(rstime::nowUs() + 10'000);
  }
  mode_ = block_->mode;
  const bool blockDetections = mode_ == simcam::kModeDetections;
  if (blockDetections && block_->visionFrameBytes != sizeof(VisionFrame)) {
    ::munmap(block_, mapped_);
    block_ = nullptr;
    throw CameraError("sim camera " + name_ + ": detections of another layout (" +
                      std::to_string(sizeof(VisionFrame)) + " bytes here): rebuild the simulator and runswift together");
  }
  if (blockDetections != detections) {
    ::munmap(block_, mapped_);
    block_ = nullptr;
    throw CameraError(std::string("sim camera ") + name_ + ": the simulator writes " +
                      (blockDetections ? "perfect-perception detections (use vision.camera=perfect)"
                                       : "rendered frames (use vision.camera=sim)") +
                      " but this runswift wants " + (detections ? "detections" : "frames"));
  }
  if (mode_ > simcam::kModeDetections) throw CameraError("sim camera " + name_ + ": unknown mode " + std::to_string(mode_));
  frame_.resize(std::size_t{block_->width} * block_->height * 2);
  for (int k = 0; k < 2; ++k) opened_[k] = block_->streams[k].latest.load(std::memory_order_acquire);
  lastDetections_ = block_->detections.latest.load(std::memory_order_acquire);
  block_->selected.store(index(selected_), std::memory_order_relaxed);
}

void SimCamera::select(kinematics::Camera which) {
  selected_ = which;
  block_->selected.store(static_cast<std::uint32_t>(index(which)), std::memory_order_relaxed);
}

SimCamera::~SimCamera() {
  if (block_) ::munmap(block_, mapped_);
}

void SimCamera::checkStop() const {
  if (stopRequested_ && stopRequested_()) throw CameraError("sim camera " + name_ + ": shutting down");
}

bool SimCamera::take(int k, CameraFrame& out, bool& torn) {
  simcam::CameraStream& s = block_->streams[k];
  const std::uint32_t n = s.latest.load(std::memory_order_acquire);
  if (n == 0 || n == lastRead_[k]) return false;
  simcam::Slot& slot = simcam::slotFor(s, n);
  const std::uint64_t want = std::uint64_t{n} * 2;
  if (slot.sequence.load(std::memory_order_acquire) == want) {
    const std::int64_t t = slot.timestampUs.load(std::memory_order_relaxed);
    // The other camera's frame (Selected mode) only if it is newer than the last one delivered:
    // a frame left from before a switch is stale.
    if (k != index(selected_) && t <= lastStampUs_) return false;
    std::memcpy(frame_.data(), slot.yuyv, frame_.size());
    std::atomic_thread_fence(std::memory_order_acquire);
    if (slot.sequence.load(std::memory_order_relaxed) == want) {  // not overwritten meanwhile
      // Frames published since the previous read (or since this reader opened) that it never got.
      const std::uint32_t prev = lastRead_[k] ? lastRead_[k] : opened_[k];
      if (n > prev + 1) skipped_ += n - prev - 1;
      lastRead_[k] = n;
      lastStampUs_ = t;
      controls_[static_cast<std::size_t>(k)].apply(frame_.data(), frame_.size());  // issue 18: Auto Tune's controls
      out.yuyv = frame_.data();
      out.width = static_cast<int>(block_->width);
      out.height = static_cast<int>(block_->height);
      out.timestampUs = t;
      out.which = k == 0 ? kinematics::Camera::Top : kinematics::Camera::Bottom;
      return true;
    }
  }
  torn = true;  // being written, or the writer lapped us mid-copy: try again (newer frame)
  return false;
}

bool SimCamera::takeDetections(CameraFrame& out, bool& torn) {
  simcam::DetectionStream& s = block_->detections;
  const std::uint32_t n = s.latest.load(std::memory_order_acquire);
  if (n == 0 || n == lastDetections_) return false;
  simcam::DetectionSlot& slot = simcam::slotFor(s, n);
  const std::uint64_t want = std::uint64_t{n} * 2;
  if (slot.sequence.load(std::memory_order_acquire) == want) {
    const std::int64_t t = slot.timestampUs.load(std::memory_order_relaxed);
    std::memcpy(static_cast<void*>(&detections_), static_cast<const void*>(&slot.frame), sizeof(VisionFrame));
    std::atomic_thread_fence(std::memory_order_acquire);
    if (slot.sequence.load(std::memory_order_relaxed) == want) {
      if (n > lastDetections_ + 1) skipped_ += n - lastDetections_ - 1;
      lastDetections_ = n;
      lastStampUs_ = t;
      out.yuyv = nullptr;
      out.width = static_cast<int>(block_->width);
      out.height = static_cast<int>(block_->height);
      out.timestampUs = t;
      out.which = detections_.camera;
      out.detections = &detections_;
      return true;
    }
  }
  torn = true;
  return false;
}

CameraFrame SimCamera::read() {
  const int k = index(selected_);
  const rstime::Microseconds deadline = rstime::nowUs() + rstime::Microseconds{timeoutMs_} * 1000;
  // Every pass ends at the deadline check: a newest slot that never carries its sequence (the
  // writer died mid-write, or the block is corrupt) used to loop here at 100% CPU for ever.
  while (true) {
    // The futex word first: a frame published after this load wakes the wait below.
    const std::uint32_t published = block_->published.load(std::memory_order_acquire);
    bool torn = false;
    CameraFrame f;
    if (mode_ == simcam::kModeDetections) {
      if (takeDetections(f, torn)) return f;
    } else {
      if (take(k, f, torn)) return f;
      if (mode_ == simcam::kModeSelected && take(1 - k, f, torn)) return f;
    }
    const rstime::Microseconds left = deadline - rstime::nowUs();
    if (left <= 0)
      throw CameraError("sim camera " + name_ + ": no new " +
                        (mode_ == simcam::kModeDetections ? std::string("detections")
                                                          : kinematics::cameraName(selected_) + std::string(" frame")) +
                        " for " + std::to_string(timeoutMs_) + " ms (" +
                        (torn ? "the newest slot never became complete: a corrupt block or a dead writer"
                              : "simulator stopped or paused?") +
                        ")");
    checkStop();
    if (torn)
      rstime::sleepForUs(left < 200 ? left : 200);  // a real writer finishes a frame in well under 1 ms
    else
      simcam::futexWait(block_->published, published, left < 100'000 ? left : 100'000);
  }
}

}  // namespace vision
