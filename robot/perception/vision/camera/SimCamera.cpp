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

SimCamera::SimCamera(std::string shmName, int timeoutMs, std::function<bool()> stopRequested)
    : name_(std::move(shmName)), timeoutMs_(timeoutMs), stopRequested_(std::move(stopRequested)) {
  if (timeoutMs_ <= 0) throw CameraError("sim camera " + name_ + ": timeout must be positive");
  // The simulator may not have created the block yet: try until the timeout.
  const rstime::Microseconds deadline = rstime::nowUs() + rstime::Microseconds{timeoutMs_} * 1000;
  int fd = -1;
  std::string why;
  while (true) {
    fd = ::shm_open(name_.c_str(), O_RDONLY, 0);
    if (fd >= 0) {
      struct stat st {};
      if (::fstat(fd, &st) == 0 && static_cast<std::size_t>(st.st_size) >= sizeof(simcam::Block)) {
        void* p = ::mmap(nullptr, sizeof(simcam::Block), PROT_READ, MAP_SHARED, fd, 0);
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
  frame_.resize(std::size_t{block_->width} * block_->height * 2);
  for (int k = 0; k < 2; ++k) opened_[k] = block_->streams[k].latest.load(std::memory_order_acquire);
}

SimCamera::~SimCamera() {
  if (block_) ::munmap(block_, mapped_);
}

void SimCamera::checkStop() const {
  if (stopRequested_ && stopRequested_()) throw CameraError("sim camera " + name_ + ": shutting down");
}

CameraFrame SimCamera::read() {
  const int k = index(selected_);
  simcam::CameraStream& s = block_->streams[k];
  const rstime::Microseconds deadline = rstime::nowUs() + rstime::Microseconds{timeoutMs_} * 1000;
  // Every pass ends at the deadline check: a newest slot that never carries its sequence (the
  // writer died mid-write, or the block is corrupt) used to loop here at 100% CPU for ever.
  while (true) {
    const std::uint32_t n = s.latest.load(std::memory_order_acquire);
    bool torn = false;
    if (n != 0 && n != lastRead_[k]) {
      simcam::Slot& slot = simcam::slotFor(s, n);
      const std::uint64_t want = std::uint64_t{n} * 2;
      if (slot.sequence.load(std::memory_order_acquire) == want) {
        const std::int64_t t = slot.timestampUs.load(std::memory_order_relaxed);
        std::memcpy(frame_.data(), slot.yuyv, frame_.size());
        std::atomic_thread_fence(std::memory_order_acquire);
        if (slot.sequence.load(std::memory_order_relaxed) == want) {  // not overwritten meanwhile
          // Frames published since the previous read (or since this reader opened) that it never got.
          const std::uint32_t prev = lastRead_[k] ? lastRead_[k] : opened_[k];
          if (n > prev + 1) skipped_ += n - prev - 1;
          lastRead_[k] = n;
          CameraFrame f;
          f.yuyv = frame_.data();
          f.width = static_cast<int>(block_->width);
          f.height = static_cast<int>(block_->height);
          f.timestampUs = t;
          f.which = selected_;
          return f;
        }
      }
      torn = true;  // being written, or the writer lapped us mid-copy: try again (newer frame)
    }
    const rstime::Microseconds left = deadline - rstime::nowUs();
    if (left <= 0)
      throw CameraError("sim camera " + name_ + ": no new " + kinematics::cameraName(selected_) + " frame for " +
                        std::to_string(timeoutMs_) + " ms (" +
                        (torn ? "the newest slot never became complete: a corrupt block or a dead writer"
                              : "simulator stopped or paused?") +
                        ")");
    checkStop();
    if (torn)
      rstime::sleepForUs(left < 200 ? left : 200);  // a real writer finishes a frame in well under 1 ms
    else
      simcam::futexWait(s.latest, n, left < 100'000 ? left : 100'000);
  }
}

}  // namespace vision
