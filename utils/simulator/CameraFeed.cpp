#include "CameraFeed.hpp"

#include <fcntl.h>
#include <sys/mman.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

#include "perception/vision/camera/SimCamera.hpp"

namespace sim {

using vision::simcam::Block;

CameraFeed::CameraFeed(std::string shmName, int width, int height, Mode mode)
    : name_(std::move(shmName)), mode_(mode) {
  if (width <= 0 || height <= 0 || width > vision::simcam::kMaxWidth || height > vision::simcam::kMaxHeight ||
      width % 2)
    throw std::runtime_error("camera block " + name_ + ": frames of " + std::to_string(width) + "x" +
                             std::to_string(height) + " do not fit (even width, at most 640x480)");
  ::shm_unlink(name_.c_str());  // a block left by a crashed run
  const int fd = ::shm_open(name_.c_str(), O_RDWR | O_CREAT | O_EXCL, 0600);
  if (fd < 0) throw std::runtime_error("camera block " + name_ + ": shm_open: " + std::strerror(errno));
  if (::ftruncate(fd, sizeof(Block)) != 0) {
    const std::string why = std::strerror(errno);
    ::close(fd);
    ::shm_unlink(name_.c_str());
    throw std::runtime_error("camera block " + name_ + ": ftruncate: " + why);
  }
  void* p = ::mmap(nullptr, sizeof(Block), PROT_READ | PROT_WRITE, MAP_SHARED, fd, 0);
  ::close(fd);
  if (p == MAP_FAILED) {
    ::shm_unlink(name_.c_str());
    throw std::runtime_error("camera block " + name_ + ": mmap: " + std::strerror(errno));
  }
  block_ = static_cast<Block*>(p);  // zero-filled by ftruncate: every stream empty
  block_->version = vision::simcam::kVersion;
  block_->width = static_cast<std::uint32_t>(width);
  block_->height = static_cast<std::uint32_t>(height);
  block_->writerPid.store(::getpid());
  block_->mode = mode == Mode::Both ? vision::simcam::kModeBoth
                 : mode == Mode::Selected ? vision::simcam::kModeSelected : vision::simcam::kModeDetections;
  block_->visionFrameBytes = sizeof(vision::VisionFrame);
  std::atomic_thread_fence(std::memory_order_release);
  // The magic last: a reader that sees it sees a complete header.
  reinterpret_cast<std::atomic<std::uint32_t>*>(&block_->magic)->store(vision::simcam::kMagic,
                                                                        std::memory_order_release);
}

CameraFeed::~CameraFeed() {
  if (block_) {
    ::munmap(block_, sizeof(Block));
    ::shm_unlink(name_.c_str());
  }
}

void CameraFeed::publish(int camera, const YuvFrame& frame) {
  if (camera < 0 || camera > 1) throw std::invalid_argument("camera block: camera must be 0 (top) or 1 (bottom)");
  if (frame.width != static_cast<int>(block_->width) || frame.height != static_cast<int>(block_->height) ||
      frame.yuyv.size() != std::size_t(frame.width) * frame.height * 2)
    throw std::invalid_argument("camera block " + name_ + ": frame of the wrong size");
  vision::simcam::CameraStream& s = block_->streams[camera];
  const std::uint32_t n = s.latest.load(std::memory_order_relaxed) + 1;
  vision::simcam::Slot& slot = vision::simcam::slotFor(s, n);
  slot.sequence.store(std::uint64_t{n} * 2 - 1, std::memory_order_relaxed);
  std::atomic_thread_fence(std::memory_order_release);
  slot.timestampUs.store(frame.timestampUs, std::memory_order_relaxed);
  std::memcpy(slot.yuyv, frame.yuyv.data(), frame.yuyv.size());
  slot.sequence.store(std::uint64_t{n} * 2, std::memory_order_release);
  s.latest.store(n, std::memory_order_release);
  block_->published.fetch_add(1, std::memory_order_release);
  vision::simcam::futexWakeAll(block_->published);
  ++published_;
}

void CameraFeed::publishDetections(const vision::VisionFrame& frame, std::int64_t timestampUs) {
  vision::simcam::DetectionStream& s = block_->detections;
  const std::uint32_t n = s.latest.load(std::memory_order_relaxed) + 1;
  vision::simcam::DetectionSlot& slot = vision::simcam::slotFor(s, n);
  slot.sequence.store(std::uint64_t{n} * 2 - 1, std::memory_order_relaxed);
  std::atomic_thread_fence(std::memory_order_release);
  slot.timestampUs.store(timestampUs, std::memory_order_relaxed);
  std::memcpy(static_cast<void*>(&slot.frame), static_cast<const void*>(&frame), sizeof(vision::VisionFrame));
  slot.sequence.store(std::uint64_t{n} * 2, std::memory_order_release);
  s.latest.store(n, std::memory_order_release);
  block_->published.fetch_add(1, std::memory_order_release);
  vision::simcam::futexWakeAll(block_->published);
  ++published_;
}

int CameraFeed::selected() const { return block_->selected.load(std::memory_order_relaxed) == 1 ? 1 : 0; }

}  // namespace sim
