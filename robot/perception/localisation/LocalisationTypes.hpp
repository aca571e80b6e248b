// What localisation publishes (chapter 5): the robot's field pose with its covariance, the
// balls of §5.6 (robot-relative, ego-absolute with velocity, team) and the tracked obstacles of
// §5.7. Plain fixed-size data (the payload of the blackboard's localisation section); every
// estimate carries the clock of the frame or sensor reading it came from.
#pragma once

#include <array>
#include <cstdint>

#include "types/Coords.hpp"

namespace loc {

enum class Mode : std::uint8_t {
  Kalman,    // the uni-modal filter tracks the pose (§5.3)
  Particle,  // the particle filter searches (§5.5); the pose is the Kalman filter's guess
};

struct BallEstimate {
  bool valid = false;           // ever seen (or heard of, for the team ball)
  float x = 0, y = 0;           // mm, field frame
  float vx = 0, vy = 0;         // mm/s, field frame (§5.9 future work: the ball's velocity)
  std::array<float, 4> var{};   // covariance of (x, y), row-major, mm^2
  std::int64_t seenUs = 0;      // stamp of the frame of the last observation used
};

struct RobotRelativeBall {
  bool valid = false;
  float x = 0, y = 0;           // mm, robot-relative (forward, left)
  float vx = 0, vy = 0;         // mm/s, robot-relative
  int framesSinceSeen = 0;      // §5.6.1
  std::int64_t seenUs = 0;
  RRCoord rr() const;           // as distance and heading
};

enum class ObstacleType : std::uint8_t { Unknown, Red, Blue };

struct Obstacle {
  float x = 0, y = 0;          // mm, robot-relative
  float var = 0;               // mm^2, isotropic
  int lostCount = 0;           // cycles since last seen (§5.7)
  int seenCount = 0;
  ObstacleType type = ObstacleType::Unknown;
  bool fromSonar = false;      // the last observation was a sonar echo
};

struct LocalisationState {
  static constexpr int MAX_OBSTACLES = 8;

  AbsCoord pose{};              // mm, rad, covariance row-major
  Mode mode = Mode::Particle;   // until the first fix the particle filter searches
  bool converged = false;       // a fix since start / the last kidnap
  float kidnapFactor = 0;       // §5.4
  int particles = 0;            // live particles (§5.5)
  std::int64_t poseUs = 0;      // stamp of the newest frame or odometry reading used

  RobotRelativeBall ballRr;     // §5.6.1
  BallEstimate ballEgo;         // §5.6.2, sent to team-mates
  BallEstimate ballTeam;        // §5.6.3

  int numObstacles = 0;         // §5.7
  std::array<Obstacle, MAX_OBSTACLES> obstacles{};

  std::uint64_t updates = 0;    // observations applied in total
  std::uint64_t outliers = 0;   // observations rejected by the §5.4 test in total
  std::uint64_t rejectedInput = 0;  // NaN or impossible detections dropped before any filter
  std::uint64_t endChanges = 0;  // times the GameController's goal colours changed the ends
  std::uint64_t lockouts = 0;    // times refused two-post fixes started the particle filter
};

}  // namespace loc
