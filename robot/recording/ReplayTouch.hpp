// Touch = Replay (§6.3.2's seam; issue 18): a recording's sensor frames, one per Motion tick, in
// their turn with the recording's camera frames (recording/ReplaySource.hpp says why turns) and
// with their recorded DCM stamps, which main's SensorClock follows (ClockedTouch), so the whole
// of runswift runs on the recording's clock. After the last frame it repeats that frame every
// 10 ms of wall time (no new stamp: the clock stands still) until runswift stops.
#pragma once

#include <functional>
#include <memory>

#include "motion/touch/Touch.hpp"
#include "recording/ReplaySource.hpp"
#include "utils/time.hpp"

class ReplayTouch final : public Touch {
 public:
  ReplayTouch(std::shared_ptr<recording::ReplaySource> source, std::function<bool()> stopRequested)
      : source_(std::move(source)), stop_(std::move(stopRequested)) {}

  TouchFrame read() override {
    if (!ended_) {
      if (std::optional<TouchFrame> f = source_->nextSensors(stop_)) {
        last_ = *f;
        return last_;
      }
      ended_ = true;
    }
    rstime::sleepUntilUs(rstime::nowUs() + 10'000);
    last_.missedFrames = 0;
    return last_;
  }

 private:
  std::shared_ptr<recording::ReplaySource> source_;
  std::function<bool()> stop_;
  TouchFrame last_{};
  bool ended_ = false;
};
