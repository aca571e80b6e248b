// §5.5 the particle filter that finds the robot when the Kalman filter has lost it (picked up,
// or a high kidnap factor). No resampling: particles are generated once from the best
// observation of a frame (§5.5.4), weighted per dimension by every later observation
// (Eq 5.4-5.6), discarded below Eq 5.7's limit, and collapsed to the best one when the
// bounding box of those left is under 600 mm (§5.5.6); new particles only when none are left.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "perception/localisation/Fixes.hpp"
#include "types/Odometry.hpp"

namespace loc {

struct Particle {
  float x = 0, y = 0, theta = 0;  // mm, rad
  double wx = 1, wy = 1, wt = 1;  // per-dimension weights (Eq 5.4-5.5)
  double weight() const { return 0.35 * wx + 0.35 * wy + 0.3 * wt; }  // Eq 5.6
};

class ParticleFilter {
 public:
  ParticleFilter(const LocalisationConfig& cfg, const FieldModel& field);

  void start();  // drop every particle; the next frame generates new ones
  // The same, and the pose believed so far joins the next frame's particles as one more
  // hypothesis: when a run of bad observations, not a kidnap, raised the kidnap factor, the
  // believed pose explains the frames that follow and survives beside whatever the generation
  // made, so no wrong particle set collapses on its own (the realistic tour: edge misreads in the
  // centre circle started the filter, and a post 4.3 m away collapsed 8 particles onto a pose
  // 1.4 m off in 0.2 s while the Kalman filter's pose was 30 mm from the truth). A wrong one is
  // weighed out like any other particle.
  void start(const Eigen::Vector3f& incumbent);
  void stop() { active_ = false; particles_.clear(); }
  bool active() const { return active_; }

  // The report keeps particles still (at 30 fps, §5.5); we move them by the odometry, which
  // costs nothing and keeps a walking robot's particles where it is.
  void predict(const Odometry& delta);
  // One frame: generate if there are no particles, else weight and discard. True when the
  // particles collapsed (§5.5.6); the pose is then in `out`.
  bool update(const FrameObs& obs, Eigen::Vector3f& out);

  const std::vector<Particle>& particles() const { return particles_; }

 private:
  bool generate(const FrameObs& obs);
  bool generateFromObservations(const FrameObs& obs);
  void weighPost(Particle& p, const PostObs& o) const;
  void weighEdge(Particle& p, const EdgeObs& o) const;
  void add(float x, float y, float theta);

  const LocalisationConfig& cfg_;
  const FieldModel& field_;
  bool active_ = false;
  std::vector<Particle> particles_;
  bool haveIncumbent_ = false;
  Eigen::Vector3f incumbent_ = Eigen::Vector3f::Zero();
};

}  // namespace loc
