// §5.7 the obstacle filter (the multi-modal Kalman variant): robots seen by vision and echoes
// from the sonar, tracked robot-relative. Each cycle every hypothesis moves by odometry, grows
// its variance and ages; one unseen for too long is dropped. Each observation updates the
// closest hypothesis within the heading and distance windows, or starts a new one.
#pragma once

#include <array>

#include "perception/localisation/LocalisationConfig.hpp"
#include "perception/localisation/LocalisationTypes.hpp"
#include "types/Odometry.hpp"

namespace loc {

class ObstacleFilter {
 public:
  explicit ObstacleFilter(const LocalisationConfig& cfg) : cfg_(cfg) {}

  void predict(const Odometry& delta);
  // A robot at robot-relative (distance, heading) with distance variance varD. False if bad input.
  bool observe(float distance, float heading, float varD, ObstacleType type, bool sonar);
  void publish(LocalisationState& out) const;
  int size() const { return n_; }

 private:
  const LocalisationConfig& cfg_;
  int n_ = 0;
  std::array<Obstacle, LocalisationState::MAX_OBSTACLES> obs_{};
};

}  // namespace loc
