// A generator that stands in for one this build cannot have (the Aldebaran walk without
// NaoQi, §6.5): it delegates to another and logs once, the first time it is used, why.
#pragma once

#include <memory>
#include <string>

#include "motion/generator/Generator.hpp"
#include "utils/llog.hpp"

namespace walk {

class FallbackGenerator : public Generator {
 public:
  FallbackGenerator(std::shared_ptr<Generator> inner, std::string why)
      : inner_(std::move(inner)), why_(std::move(why)) {}
  JointValues makeJoints(const ActionCommand::All& request, const SensorValues& sensors,
                         Odometry& odometry) override {
    if (!said_) {
      llog(WARNING) << why_;
      said_ = true;
    }
    return inner_->makeJoints(request, sensors, odometry);
  }
  bool isActive() const override { return inner_->isActive(); }
  void stop() override { inner_->stop(); }
  void reset() override { inner_->reset(); }
  bool announced() const { return said_; }

 private:
  std::shared_ptr<Generator> inner_;
  std::string why_;
  bool said_ = false;
};

}  // namespace walk
