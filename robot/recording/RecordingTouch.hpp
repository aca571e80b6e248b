// A Touch decorator that hands every sensor frame to the Recorder (issue 18): what Motion saw,
// each DCM cycle, for --touch Replay to play back. The recorder only queues (never waits).
#pragma once

#include <memory>

#include "motion/touch/Touch.hpp"
#include "recording/Recorder.hpp"

namespace recording {

class RecordingTouch final : public Touch {
 public:
  RecordingTouch(std::unique_ptr<Touch> child, std::shared_ptr<Recorder> recorder)
      : child_(std::move(child)), recorder_(std::move(recorder)) {}
  TouchFrame read() override {
    TouchFrame f = child_->read();
    recorder_->sensors(f);
    return f;
  }

 private:
  std::unique_ptr<Touch> child_;
  std::shared_ptr<Recorder> recorder_;
};

}  // namespace recording
