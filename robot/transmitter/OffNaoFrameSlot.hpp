// Camera frames for the Off-Nao stream (issue 18), handed over without ever blocking Perception:
// the transmitter says it wants a frame (want()); Perception's next cycle copies its frame in if
// it can take the slot's lock at once (try_lock), else it drops the frame and counts it.
#pragma once

#include <atomic>
#include <cstdint>
#include <mutex>
#include <optional>
#include <vector>

#include "recording/PerceptionTap.hpp"
#include "recording/RecordCodec.hpp"

namespace offnao {

class OffNaoFrameSlot final : public recording::PerceptionTap {
 public:
  void want() { wanted_.store(true, std::memory_order_relaxed); }

  // Perception thread.
  void perceptionTick(const recording::PerceptionTick& t) override {
    if (!wanted_.load(std::memory_order_relaxed) || !t.frame.yuyv) return;
    std::unique_lock<std::mutex> lock(mutex_, std::try_to_lock);
    if (!lock.owns_lock()) {
      busy_.fetch_add(1, std::memory_order_relaxed);
      return;
    }
    const vision::CameraFrame& f = t.frame;
    frame_.timestampUs = f.timestampUs;
    frame_.which = f.which;
    frame_.width = f.width;
    frame_.height = f.height;
    frame_.yuyv.assign(f.yuyv, f.yuyv + static_cast<std::size_t>(f.width) * static_cast<std::size_t>(f.height) * 2);
    fresh_ = true;
    wanted_.store(false, std::memory_order_relaxed);
  }

  // Transmitter thread: the frame copied since the last take, if any.
  std::optional<recording::CameraRecord> take() {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!fresh_) return std::nullopt;
    fresh_ = false;
    return std::move(frame_);
  }
  // Frames Perception dropped because the transmitter held the slot.
  std::uint64_t busy() const { return busy_.load(std::memory_order_relaxed); }

 private:
  std::atomic<bool> wanted_{false};
  std::atomic<std::uint64_t> busy_{0};
  std::mutex mutex_;
  recording::CameraRecord frame_;
  bool fresh_ = false;
};

}  // namespace offnao
