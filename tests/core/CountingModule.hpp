// A module that only counts its ticks, for the thread watcher's tests (watcher_test, clock_test).
#pragma once

#include <atomic>

#include "thread/ThreadWatcher.hpp"

namespace coretest {

class Counter : public Module {
 public:
  explicit Counter(std::atomic<long>& n) : n_(n) {}
  void tick() override { ++n_; }

 private:
  std::atomic<long>& n_;
};

}  // namespace coretest
