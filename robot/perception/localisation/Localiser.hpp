// Chapter 5 in one stage: the pose Kalman filter and the particle filter that takes over when
// it is lost (§5.3-5.5), the ball filters (§5.6) and the obstacle filter (§5.7). Its inputs
// are explicit (LocalisationInput: Motion's odometry, action and feet; vision's newest frame;
// the team's balls) and so is its output (LocalisationState), so it runs the same inside the
// Perception thread, in tests on constructed observations, and in the benchmark.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <span>

#include "perception/localisation/BallFilter.hpp"
#include "perception/localisation/FieldLineMap.hpp"
#include "perception/localisation/FieldModel.hpp"
#include "perception/localisation/LocalisationConfig.hpp"
#include "perception/localisation/LocalisationTypes.hpp"
#include "perception/localisation/ObstacleFilter.hpp"
#include "perception/localisation/ParticleFilter.hpp"
#include "perception/localisation/PoseFilter.hpp"
#include "perception/vision/VisionTypes.hpp"
#include "types/ActionCommand.hpp"
#include "types/Odometry.hpp"

namespace loc {

struct LocalisationInput {
  std::int64_t nowUs = 0;        // stamp of Motion's newest sensor reading (the odometry's)
  Odometry odometry{};           // accumulated since start (Motion's blackboard)
  ActionCommand::Body::ActionType action = ActionCommand::Body::NONE;  // what Motion runs
  float footPressureKg = -1;     // total FSR; negative: unknown
  const vision::VisionFrame* frame = nullptr;  // a new frame this cycle, else null
  std::array<float, 2> sonarMm{};  // left, right echoes; <= 0 none
  std::span<const TeamBall> teamBalls{};
  // The goal we attack (at +x) as the GameController says it this half (v7's goal colours),
  // Blue or Yellow; anything else: keep localisation.opponentgoal / what it said last.
  vision::Colour opponentGoal = vision::Unclassified;
};

class Localiser {
 public:
  explicit Localiser(const LocalisationConfig& cfg);

  void tick(const LocalisationInput& in, LocalisationState& out);

  // For tests and tools: start from a known pose (as after the particle filter's collapse).
  void setPose(float x, float y, float theta, float sdXY, float sdThetaRad);
  const PoseFilter& kalman() const { return kf_; }
  const ParticleFilter& particles() const { return pf_; }
  bool pickedUp() const { return pickedUp_; }

 private:
  void updatePose(const FrameObs& obs);
  void kidnapped(float factor, bool keepIncumbent = false);
  void changeEnds(vision::Colour opponent);

  LocalisationConfig cfg_;
  FieldModel field_;
  std::shared_ptr<const FieldLineMap> map_;
  PoseFilter kf_;
  ParticleFilter pf_;
  BallFilter ball_;
  ObstacleFilter obstacles_;
  FrameObs obs_{};
  bool haveOdometry_ = false;
  Odometry lastOdometry_{};
  std::int64_t lastUs_ = 0;
  std::int64_t offGroundSinceUs_ = -1;
  bool pickedUp_ = false;
  bool down_ = false;  // Motion was falling or getting up (DEAD, GETUP_*) last cycle
  bool converged_ = false;
  // The particle filter was started by the kidnap factor (not a pick-up or the start): the
  // Kalman filter may prove itself right again and call it off.
  bool pfFromFactor_ = false;
  std::int64_t poseUs_ = 0;
  std::uint64_t updates_ = 0, outliers_ = 0, rejected_ = 0, endChanges_ = 0, lockouts_ = 0;
  float globalRejected_ = 0;  // recent share of two-post fixes the outlier test refused
};

}  // namespace loc
