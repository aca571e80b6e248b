// ClippedGenerator (§6.3.3): wraps the whole generator tree and clips every joint command to
// the motor's range and to its maximum velocity per 10 ms cycle, so no generator bug can
// command a jump. A NaN angle holds the previous command. Counts what it clipped.
#pragma once

#include <cstdint>
#include <memory>

#include "motion/generator/Generator.hpp"

class ClippedGenerator : public Generator {
 public:
  static constexpr float kCycleSeconds = 0.01f;
  explicit ClippedGenerator(std::unique_ptr<Generator> inner);
  JointValues makeJoints(const ActionCommand::All& request, const SensorValues& sensors,
                         Odometry& odometry) override;
  bool isActive() const override { return inner_->isActive(); }
  void stop() override { inner_->stop(); }
  ActionCommand::Body::ActionType overriding() const override { return inner_->overriding(); }
  void reset() override;

  std::uint64_t clippedRange() const { return clippedRange_; }
  std::uint64_t clippedVelocity() const { return clippedVelocity_; }
  std::uint64_t rejectedNaN() const { return rejectedNaN_; }

 private:
  std::unique_ptr<Generator> inner_;
  JointValues last_{};
  bool haveLast_ = false;
  std::uint64_t clippedRange_ = 0, clippedVelocity_ = 0, rejectedNaN_ = 0;
};
