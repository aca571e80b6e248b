// ActionGenerator (§6.11): plays a .pos keyframe script (get-ups, goalie sit, ...). Each
// keyframe is reached in its duration with a cosine ease (zero velocity at every keyframe, the
// report's moveSin), starting from the angles measured when the action began. A script plays
// to its end: stop() is only honoured between runs, because stopping a get-up half-way leaves
// the robot on the floor.
//
// Issue 16: a keyframe with a hold (PosFile.hpp) then keeps commanding its pose until the
// joints have arrived, compared on the measured angles rather than on time: every joint
// within kArriveRad of it, or all of them stopped (stalled against their load or the carpet:
// none moved more than kStillRad over kStillCycles), or the hold's time is up. Real motors
// under load follow their torque-speed line and lag the keyframe's schedule; the next
// keyframe must not start from a pose the robot has not reached.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "motion/generator/Generator.hpp"
#include "motion/generator/PosFile.hpp"

class ActionGenerator : public Generator {
 public:
  static constexpr float kArriveRad = 0.05f;  // 2.9 deg: a few times the backlash and encoder step
  static constexpr float kStillRad = 0.01f;   // 0.6 deg over kStillCycles: above the encoders' noise
  static constexpr int kStillCycles = 5;      // 50 ms: longer than the 40 ms command-to-sensor loop

  ActionGenerator(std::string name, std::vector<Keyframe> script);
  JointValues makeJoints(const ActionCommand::All& request, const SensorValues& sensors,
                         Odometry& odometry) override;
  bool isActive() const override { return running_; }
  void stop() override {}
  void reset() override;
  const std::string& name() const { return name_; }
  // The scheduled time only; holds add up to their hold time each.
  float totalDurationMs() const;
  // The keyframe being played (0-based; the script's size once it has ended) and how long the
  // current hold has waited (0 when not holding): for tools that print per keyframe.
  std::size_t keyframe() const { return index_; }
  float heldMs() const { return heldMs_; }

 private:
  bool arrived(const Keyframe& to, const SensorValues& sensors);

  std::string name_;
  std::vector<Keyframe> script_;
  bool running_ = false;
  bool started_ = false;
  std::size_t index_ = 0;
  float tMs_ = 0;
  float heldMs_ = 0;
  Keyframe from_{};
  // The last kStillCycles + 1 measured poses while holding (a ring).
  std::array<std::array<float, body::Joints::NUM>, kStillCycles + 1> recent_{};
  int recentCount_ = 0;
};
