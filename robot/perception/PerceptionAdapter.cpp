#include "perception/PerceptionAdapter.hpp"

#include "utils/llog.hpp"

PerceptionAdapter::PerceptionAdapter(const Section<MotionBlackboard>& motion, std::shared_ptr<vision::Camera> camera,
                                     std::vector<std::unique_ptr<PerceptionStage>> stages)
    : motionIn_(motion), camera_(std::move(camera)), stages_(std::move(stages)) {
  for (const auto& s : stages_) s->resume(cycle_);
}

void PerceptionAdapter::tick() {
  cycle_.frame = {};
  if (camera_) cycle_.frame = camera_->read();  // blocks until the next frame
  cycle_.newFrame = false;
  cycle_.selectCamera.reset();

  cycle_.motion = motionIn_.read();
  if (cycle_.motion.ticks == lastMotionTicks_ && cycle_.motion.ticks != 0)
    llog(VERBOSE) << "no new sensor data since the last perception cycle";
  lastMotionTicks_ = cycle_.motion.ticks;

  for (const auto& s : stages_) s->run(cycle_);
  if (camera_ && cycle_.selectCamera) camera_->select(*cycle_.selectCamera);
}
