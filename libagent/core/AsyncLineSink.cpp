#include "core/AsyncLineSink.hpp"

#include <utility>

namespace libagent {

AsyncLineSink::AsyncLineSink(Sink sink, std::size_t capacity)
    : sink_(std::move(sink)), capacity_(capacity), worker_([this] { run(); }) {}

AsyncLineSink::~AsyncLineSink() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
  }
  wake_.notify_one();
  worker_.join();
}

bool AsyncLineSink::push(std::string_view line) noexcept {
  std::unique_lock<std::mutex> lock(mutex_, std::try_to_lock);  // the worker holds it for a swap
  if (!lock.owns_lock() || stopping_ || queue_.size() >= capacity_) {
    ++dropped_;
    return false;
  }
  try {
    queue_.emplace_back(line);
  } catch (...) {  // out of memory: drop, never throw into the DCM
    ++dropped_;
    return false;
  }
  lock.unlock();
  wake_.notify_one();
  return true;
}

std::uint64_t AsyncLineSink::dropped() const noexcept { return dropped_.load(std::memory_order_relaxed); }

void AsyncLineSink::run() {
  std::deque<std::string> batch;
  while (true) {
    {
      std::unique_lock<std::mutex> lock(mutex_);
      wake_.wait(lock, [this] { return stopping_ || !queue_.empty(); });
      if (queue_.empty() && stopping_) return;
      batch.swap(queue_);  // hold the lock for a swap only: push() finds it free again at once
    }
    for (const std::string& line : batch) {
      try {
        sink_(line);
      } catch (...) {  // a failing sink (closed stderr, no speech engine) loses its line only
      }
    }
    batch.clear();
  }
}

}  // namespace libagent
