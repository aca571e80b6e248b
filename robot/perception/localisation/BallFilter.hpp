// §5.6 the ball filters.
//  - Robot-relative (§5.6.1): the report's learning rate 0.6 on each observation, moved by
//    odometry between frames, with a count of frames since the ball was seen. For close work.
//  - Ego (§5.6.2): the ball in field coordinates; the observation's variance plus the robot
//    pose's. We make it a constant-velocity Kalman filter (x, y, vx, vy) with rolling friction,
//    which is the ball velocity §5.9 names as future work. Sent to team-mates.
//  - Team (§5.6.3): the own ego ball fused once with each team-mate's.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <span>

#include "perception/localisation/LocalisationConfig.hpp"
#include "perception/localisation/LocalisationTypes.hpp"
#include "types/Odometry.hpp"

namespace loc {

struct TeamBall {
  float x = 0, y = 0;          // mm, field
  std::array<float, 4> var{};  // mm^2
  std::int64_t seenUs = 0;     // when the team-mate saw it, on our clock
};

class BallFilter {
 public:
  explicit BallFilter(const LocalisationConfig& cfg) : cfg_(cfg) {}

  // Advance to `nowUs`; `delta` is the robot's odometry since the last call.
  void predict(std::int64_t nowUs, const Odometry& delta);
  // A ball seen at robot-relative (x, y) mm with that 2x2 covariance, by a robot at `pose`
  // (x, y, theta) with covariance `poseCov`, at `nowUs` (the clock predict runs on) in the
  // frame stamped `stampUs` (published as seenUs). False if rejected as bad input.
  bool observe(std::int64_t nowUs, std::int64_t stampUs, float x, float y, const Eigen::Matrix2f& rrCov, const Eigen::Vector3f& pose,
               const Eigen::Matrix3f& poseCov);
  // A frame without the ball (§5.6.1 counts them).
  void missed() { ++framesSinceSeen_; }
  // The team ball from our ego ball and the team-mates' (§5.6.3).
  void fuseTeam(std::int64_t nowUs, std::span<const TeamBall> mates);
  // Fills ballRr (from the robot's pose for its velocity), ballEgo, ballTeam.
  void publish(const Eigen::Vector3f& pose, LocalisationState& out) const;

 private:
  const LocalisationConfig& cfg_;
  // Robot-relative.
  bool rrValid_ = false;
  float rrX_ = 0, rrY_ = 0;
  int framesSinceSeen_ = 0;
  std::int64_t rrSeenUs_ = 0;
  // Ego: state (x, y, vx, vy).
  bool egoValid_ = false;
  Eigen::Vector4f s_ = Eigen::Vector4f::Zero();
  Eigen::Matrix4f P_ = Eigen::Matrix4f::Identity();
  std::int64_t egoUs_ = 0, egoSeenUs_ = 0;  // on the predict clock
  std::int64_t egoStampUs_ = 0;             // the frame's stamp
  int rejected_ = 0;  // observations in a row the gate refused (a kicked ball: start again)
  BallEstimate team_;
};

}  // namespace loc
