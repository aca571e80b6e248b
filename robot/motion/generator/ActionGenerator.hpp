// ActionGenerator (§6.11): plays a .pos keyframe script (get-ups, goalie sit, ...). Each
// keyframe is reached in its duration with a cosine ease (zero velocity at every keyframe, the
// report's moveSin), starting from the angles measured when the action began. A script plays
// to its end: stop() is only honoured between runs, because stopping a get-up half-way leaves
// the robot on the floor.
#pragma once

#include <string>
#include <vector>

#include "motion/generator/Generator.hpp"
#include "motion/generator/PosFile.hpp"

class ActionGenerator : public Generator {
 public:
  ActionGenerator(std::string name, std::vector<Keyframe> script);
  JointValues makeJoints(const ActionCommand::All& request, const SensorValues& sensors,
                         Odometry& odometry) override;
  bool isActive() const override { return running_; }
  void stop() override {}
  void reset() override;
  const std::string& name() const { return name_; }
  float totalDurationMs() const;

 private:
  std::string name_;
  std::vector<Keyframe> script_;
  bool running_ = false;
  bool started_ = false;
  std::size_t index_ = 0;
  float tMs_ = 0;
  Keyframe from_{};
};
