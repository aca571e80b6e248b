#include "perception/localisation/Localiser.hpp"

#include <cmath>

#include "perception/localisation/Fixes.hpp"

namespace loc {

namespace {
constexpr float CYCLE_US = 1e6f / 30;  // the report's process noise is per 30 Hz cycle
// §5.4 [C]: REF_PICKUP sets the kidnap factor to 10; the Kalman filter resumes at 0.01.
constexpr float KIDNAP_PICKUP = 10;
constexpr float KIDNAP_RESUME = 0.01f;
// The two-post fixes' rejection rate is an average over about 1 / GLOBAL_RATE of them.
constexpr float GLOBAL_RATE = 0.1f;
}  // namespace

Localiser::Localiser(const LocalisationConfig& cfg)
    : cfg_(cfg), field_(cfg_),
      map_(FieldLineMap::shared(field_.halfCarpetX(), field_.halfCarpetY(), cfg_.lineClipMm)),
      kf_(cfg_), pf_(cfg_, field_), ball_(cfg_), obstacles_(cfg_) {
  pf_.start();  // nobody knows where we are yet
}

void Localiser::setPose(float x, float y, float theta, float sdXY, float sdThetaRad) {
  kf_.reset(x, y, theta, sdXY, sdThetaRad);
  kf_.setKidnapFactor(KIDNAP_RESUME);
  pf_.stop();
  converged_ = true;
}

void Localiser::kidnapped(float factor, bool keepIncumbent) {
  kf_.setKidnapFactor(factor);
  if (!pf_.active()) {
    if (keepIncumbent) pf_.start(kf_.mean());
    else pf_.start();
  }
  converged_ = false;
  pfFromFactor_ = false;
}

void Localiser::updatePose(const FrameObs& obs) {
  const bool full = kf_.full();
  auto count = [&](const UpdateResult& r) {
    if (r.applied) ++updates_;
    if (r.outlier) ++outliers_;
    return r.applied;
  };
  auto applyFix = [&](const PoseFix& f, bool global) { return count(kf_.updatePose(f.pose, f.var, f.axes, global)); };
  // [C] order: two posts, (edge sanity: done in sanitise), post + edge, edges, lines, one post.
  bool globalDone = false;
  if (obs.numPosts == 2) {
    PoseFix f;
    if (twoPostFix(cfg_, field_, obs.posts[0], obs.posts[1], f)) {
      globalDone = true;
      const bool applied = applyFix(f, true);
      // How often the two-post fixes, which do not depend on the state, disagree with it.
      globalRejected_ = (1 - GLOBAL_RATE) * globalRejected_ + GLOBAL_RATE * (applied ? 0.0f : 1.0f);
    }
  }
  if (!globalDone && obs.numPosts == 1 && obs.numEdges >= 1) {
    std::array<PoseFix, 8> hyps;
    const int n = postEdgeHypotheses(cfg_, field_, obs.posts[0], obs.edges[0], obs.numEdges == 2 ? &obs.edges[1] : nullptr,
                                     hyps);
    // §5.3.2.2: a global update only when exactly one hypothesis survives.
    if (n == 1) globalDone = applyFix(hyps[0], true) || true;
  }
  for (int i = 0; i < obs.numEdges; ++i) {
    const EdgeObs& e = obs.edges[static_cast<std::size_t>(i)];
    const int k = matchEdge(field_, kf_.mean()[2], e);
    if (k < 0) continue;
    const EdgeLine& line = field_.edges()[static_cast<std::size_t>(k)];
    if (full) count(kf_.updateEdge(line, e.d, e.phi, e.varD, e.varH));
    else applyFix(edgeFix(line, e, kf_.mean()), false);
  }
  PoseFix lines;
  if (fieldLineFix(cfg_, *map_, obs, kf_.mean(), lines))
    count(kf_.updatePose(lines.pose, lines.var, lines.axes, false, full));
  if (!globalDone && obs.numPosts == 1) {
    const PostObs& p = obs.posts[0];
    if (full) {
      // §5.3.1.2 with the covariance: the candidate with the smaller normalised error.
      std::array<field::Point, 2> cands;
      const int nc = field_.candidates(p.colour, p.side, cands);
      int best = 0;
      for (int c = 1; c < nc; ++c)
        if (kf_.postError(cands[static_cast<std::size_t>(c)], p.d, p.h, p.varD, p.varH) <
            kf_.postError(cands[0], p.d, p.h, p.varD, p.varH))
          best = c;
      if (nc) count(kf_.updatePost(cands[static_cast<std::size_t>(best)], p.d, p.h, p.varD, p.varH));
    } else {
      PoseFix f;
      if (singlePostFix(cfg_, field_, p, kf_.mean(), f)) applyFix(f, false);
    }
  }
}

void Localiser::changeEnds(vision::Colour opponent) {
  // The field frame is ours (own goal at -x), the goal colours are the world's: when the
  // GameController says we now attack the other colour, the same place has the mirrored
  // coordinates. The ball and obstacles are robot-relative and stay as they are.
  field_.setOpponent(opponent);
  kf_.mirror();
  if (pf_.active()) pf_.start();
  ++endChanges_;
}

void Localiser::tick(const LocalisationInput& in, LocalisationState& out) {
  using Body = ActionCommand::Body;
  if ((in.opponentGoal == vision::Blue || in.opponentGoal == vision::Yellow) && in.opponentGoal != field_.opponent())
    changeEnds(in.opponentGoal);
  // Odometry since the last cycle (Motion accumulates it, §6.3.3).
  Odometry delta{};
  const bool odomOk = std::isfinite(in.odometry.forward) && std::isfinite(in.odometry.left) &&
                      std::isfinite(in.odometry.turn);
  if (odomOk) {
    if (haveOdometry_) {
      delta = {in.odometry.forward - lastOdometry_.forward, in.odometry.left - lastOdometry_.left,
               in.odometry.turn - lastOdometry_.turn};
    }
    lastOdometry_ = in.odometry;
    haveOdometry_ = true;
  } else {
    ++rejected_;
  }
  const float cycles = lastUs_ && in.nowUs > lastUs_ ? static_cast<float>(in.nowUs - lastUs_) / CYCLE_US : 1.0f;
  lastUs_ = std::max(lastUs_, in.nowUs);

  // Falling or getting up: Motion's fall guard has the body (§7.4).
  const bool down = in.action == Body::DEAD || in.action == Body::GETUP_FRONT || in.action == Body::GETUP_BACK;
  // Picked up (§5.5): REF_PICKUP from Motion, or the feet off the ground for a while, unless the
  // robot is down: lying there and getting up the feet carry nothing either, and taking that for
  // a pick-up threw away a pose 0.2 m from the truth (a realistic tour pushed over: the particle
  // filter then collapsed onto the other end's mirror pose, 3.7 m off for 54 s).
  bool lifted = in.action == Body::REF_PICKUP;
  if (in.footPressureKg >= 0 && std::isfinite(in.footPressureKg)) {
    if (in.footPressureKg < cfg_.pickupFsrKg && !down) {
      if (offGroundSinceUs_ < 0) offGroundSinceUs_ = in.nowUs;
      if (static_cast<float>(in.nowUs - offGroundSinceUs_) * 1e-6f >= cfg_.pickupTimeS) lifted = true;
    } else {
      offGroundSinceUs_ = -1;
    }
  }
  if (lifted) {
    // [C] REF_PICKUP: the variance is the whole field and the kidnap factor 10; the particle
    // filter waits for the robot to be put down.
    kf_.resetUnknown();
    kidnapped(KIDNAP_PICKUP);
  }
  pickedUp_ = lifted;

  kf_.predict(delta, cycles);
  pf_.predict(delta);
  ball_.predict(in.nowUs, delta);
  obstacles_.predict(delta);
  poseUs_ = std::max(poseUs_, in.nowUs);

  // [C] no pose updates while lifted, dead or getting up: the camera sees nonsense.
  const bool skip = lifted || down;
  if (down_ && !down && !lifted) kf_.widen(cfg_.fallSdMm, units::deg2rad(cfg_.fallSdDeg));
  down_ = down;
  if (in.frame) {
    rejected_ += static_cast<std::uint64_t>(sanitise(*in.frame, cfg_, obs_));
    if (!skip) {
      updatePose(obs_);
      poseUs_ = std::max(poseUs_, in.frame->timestampUs);
      if (!pf_.active() && kf_.kidnapFactor() > cfg_.kidnapThreshold) {
        // Suspected, not known (no pick-up): the pose so far stays a hypothesis.
        kidnapped(kf_.kidnapFactor(), true);
        pfFromFactor_ = true;
      } else if (!pf_.active() && globalRejected_ > cfg_.globalRejectLost) {
        // Locked out: the estimate is wrong and the outlier test now refuses the observations
        // that would correct it, while the ones it happens to fit keep the kidnap factor low
        // (loc_two.scn: two posts and the lines rejected every frame for 30 s, the factor at 1.1-1.8).
        // Fixes that need no prior disagreeing most of the time say so; the particle filter,
        // which needs no prior either, decides, and runs until it collapses.
        kidnapped(kf_.kidnapFactor());
        globalRejected_ = 0;
        ++lockouts_;
      }
      Eigen::Vector3f p;
      if (pf_.active() && pfFromFactor_ && kf_.kidnapFactor() < cfg_.kidnapResume) {
        // The kidnap factor fell back: the frames since agree with the Kalman filter again, so
        // a run of bad observations, not a kidnap, raised it. The particle filter is called
        // off rather than left to collapse onto whichever hypothesis the next frames favour:
        // in the simulator such collapses moved a pose that was within 30 mm 3.5 m away.
        pf_.stop();
        pfFromFactor_ = false;
        converged_ = true;
      } else if (pf_.active() && pf_.update(obs_, p)) {
        // §5.5.6: the one particle left is the Kalman filter's new state.
        kf_.reset(p[0], p[1], p[2], cfg_.handoverSdMm, units::deg2rad(cfg_.handoverSdDeg));
        kf_.setKidnapFactor(KIDNAP_RESUME);
        globalRejected_ = 0;
        converged_ = true;
        pfFromFactor_ = false;
      }
    }
    const vision::VisionFrame& f = *in.frame;
    if (f.ballSeen && f.ball.rrValid) {
      const RRCoord& rr = f.ball.rr;
      const float c = std::cos(rr.heading), s = std::sin(rr.heading);
      Eigen::Matrix2f J;
      J << c, -rr.distance * s, s, rr.distance * c;
      Eigen::Matrix2f R;
      R << rr.var[0], rr.var[1], rr.var[2], rr.var[3];
      if (!(rr.var[0] >= 0) || !(rr.var[3] >= 0) ||
          !ball_.observe(in.nowUs, f.timestampUs, rr.x(), rr.y(), J * R * J.transpose(), kf_.mean(), kf_.cov()))
        ++rejected_;
    } else {
      ball_.missed();
    }
    const int nr = std::clamp(f.numRobots, 0, vision::VisionFrame::MAX_ROBOTS);
    for (int i = 0; i < nr; ++i) {
      const vision::RobotDetection& r = f.robots[static_cast<std::size_t>(i)];
      if (!r.rrValid) continue;
      const ObstacleType t = r.team == vision::Red ? ObstacleType::Red : r.team == vision::Blue ? ObstacleType::Blue
                                                                                               : ObstacleType::Unknown;
      if (!obstacles_.observe(r.rr.distance, r.rr.heading, r.rr.var[0], t, false)) ++rejected_;
    }
  }
  if (cfg_.useSonar) {
    // Nao sonar: the two transducers look about 25 degrees to each side (§6).
    const float heading[2] = {units::deg2rad(25), units::deg2rad(-25)};
    for (int i = 0; i < 2; ++i) {
      const float d = in.sonarMm[static_cast<std::size_t>(i)];
      if (std::isfinite(d) && d > 300 && d <= cfg_.sonarMaxMm)
        obstacles_.observe(d, heading[i], 100.0f * 100.0f, ObstacleType::Unknown, true);
    }
  }
  ball_.fuseTeam(in.nowUs, in.teamBalls);

  kf_.clampTo(field_.halfPlayX(), field_.halfPlayY());
  const Eigen::Vector3f& m = kf_.mean();
  const Eigen::Matrix3f& P = kf_.cov();
  out.pose.x = m[0], out.pose.y = m[1], out.pose.theta = m[2];
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) out.pose.var[static_cast<std::size_t>(r * 3 + c)] = P(r, c);
  out.mode = pf_.active() ? Mode::Particle : Mode::Kalman;
  out.converged = converged_;
  out.kidnapFactor = kf_.kidnapFactor();
  out.particles = static_cast<int>(pf_.particles().size());
  out.poseUs = poseUs_;
  ball_.publish(m, out);
  obstacles_.publish(out);
  out.updates = updates_;
  out.outliers = outliers_;
  out.rejectedInput = rejected_;
  out.endChanges = endChanges_;
  out.lockouts = lockouts_;
}

}  // namespace loc
