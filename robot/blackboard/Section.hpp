// One blackboard section (architecture.md): a value with exactly one writing thread and any
// number of readers, each of which gets a consistent snapshot (a copy taken under a lock
// held only for the copy). The first thread that writes becomes the section's writer; a write
// from any other thread is a programming error and throws std::logic_error naming the section.
// The lock is priority-inheriting, so the real-time Motion thread reading a section is never
// held up for long by a low-priority writer (priority inversion).
#pragma once

#include <atomic>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <thread>
#include <utility>

#include "blackboard/PiMutex.hpp"

template <typename T>
class Section {
 public:
  explicit Section(std::string name, T initial = T{}) : name_(std::move(name)), value_(std::move(initial)) {}
  Section(const Section&) = delete;
  Section& operator=(const Section&) = delete;

  void write(const T& v) {
    checkWriter();
    PiLock lock(mutex_);
    value_ = v;
    ++version_;
  }

  // Modify in place (for large sections where a copy per write would be wasteful).
  template <typename F>
  void update(F&& f) {
    checkWriter();
    PiLock lock(mutex_);
    f(value_);
    ++version_;
  }

  T read() const {
    PiLock lock(mutex_);
    return value_;
  }

  // The snapshot and how many writes it reflects, taken together.
  std::pair<T, std::uint64_t> readVersioned() const {
    PiLock lock(mutex_);
    return {value_, version_};
  }

  std::uint64_t version() const {
    PiLock lock(mutex_);
    return version_;
  }

  const std::string& name() const { return name_; }

  // Hand the section to a new writer (a thread that replaces a stopped one).
  void releaseWriter() { writer_.store(std::thread::id{}); }

 private:
  void checkWriter() {
    const std::thread::id me = std::this_thread::get_id();
    std::thread::id expected{};
    if (writer_.compare_exchange_strong(expected, me) || expected == me) return;
    throw std::logic_error("blackboard section '" + name_ +
                           "' written by a second thread; each section has exactly one writer");
  }

  const std::string name_;
  mutable PiMutex mutex_;
  T value_;
  std::uint64_t version_ = 0;
  std::atomic<std::thread::id> writer_{};
};
