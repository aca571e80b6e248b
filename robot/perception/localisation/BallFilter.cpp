#include "perception/localisation/BallFilter.hpp"

#include <Eigen/Dense>
#include <cmath>

namespace loc {

namespace {
float sq(float v) { return v * v; }
constexpr float GATE2 = 16;      // Mahalanobis^2 beyond which an observation does not fit the track
constexpr int RESTART_AFTER = 3;  // misfits in a row that restart the track at the observation
}  // namespace

RRCoord RobotRelativeBall::rr() const {
  RRCoord r;
  r.distance = std::hypot(x, y);
  r.heading = std::atan2(y, x);
  return r;
}

void BallFilter::predict(std::int64_t nowUs, const Odometry& d) {
  if (std::isfinite(d.forward) && std::isfinite(d.left) && std::isfinite(d.turn) && rrValid_) {
    // The robot moved by d: the ball moves the other way in its frame.
    const float x = rrX_ - d.forward, y = rrY_ - d.left, c = std::cos(-d.turn), s = std::sin(-d.turn);
    rrX_ = x * c - y * s;
    rrY_ = x * s + y * c;
  }
  if (!egoValid_) return;
  const float dt = static_cast<float>(nowUs - egoUs_) * 1e-6f;
  if (!(dt > 0)) return;
  egoUs_ = nowUs;
  if (static_cast<float>(nowUs - egoSeenUs_) * 1e-6f > cfg_.ballTimeoutS) {
    egoValid_ = false;
    return;
  }
  // Constant velocity with rolling friction; white-noise acceleration.
  const float decay = std::exp(-cfg_.ballFriction * dt);
  Eigen::Matrix4f F = Eigen::Matrix4f::Identity();
  F(0, 2) = F(1, 3) = cfg_.ballFriction > 1e-6f ? (1 - decay) / cfg_.ballFriction : dt;  // integral of the decay
  F(2, 2) = F(3, 3) = decay;
  const float q = sq(cfg_.ballAccelSd);
  Eigen::Matrix4f Q = Eigen::Matrix4f::Zero();
  Q(0, 0) = Q(1, 1) = q * dt * dt * dt * dt / 4;
  Q(0, 2) = Q(2, 0) = Q(1, 3) = Q(3, 1) = q * dt * dt * dt / 2;
  Q(2, 2) = Q(3, 3) = q * dt * dt;
  s_ = F * s_;
  P_ = F * P_ * F.transpose() + Q;
}

bool BallFilter::observe(std::int64_t nowUs, std::int64_t stampUs, float x, float y, const Eigen::Matrix2f& rrCov,
                         const Eigen::Vector3f& pose, const Eigen::Matrix3f& poseCov) {
  if (!std::isfinite(x) || !std::isfinite(y) || !rrCov.allFinite() || !pose.allFinite() || !poseCov.allFinite() ||
      std::hypot(x, y) > 12000)
    return false;
  // §5.6.1.
  if (!rrValid_) rrX_ = x, rrY_ = y;
  rrX_ += cfg_.ballRrAlpha * (x - rrX_);
  rrY_ += cfg_.ballRrAlpha * (y - rrY_);
  rrValid_ = true;
  framesSinceSeen_ = 0;
  rrSeenUs_ = stampUs;
  // §5.6.2: into the field by the pose; the pose's covariance adds to the observation's.
  const float c = std::cos(pose[2]), s = std::sin(pose[2]);
  const Eigen::Vector2f z(pose[0] + x * c - y * s, pose[1] + x * s + y * c);
  Eigen::Matrix2f Rot;
  Rot << c, -s, s, c;
  Eigen::Matrix<float, 2, 3> Jp;
  Jp << 1, 0, -(x * s + y * c), 0, 1, x * c - y * s;
  Eigen::Matrix2f R = Rot * rrCov * Rot.transpose() + Jp * poseCov * Jp.transpose();
  R += Eigen::Matrix2f::Identity() * sq(cfg_.ballSdMm);
  if (egoValid_ && nowUs > egoUs_) predict(nowUs, {});
  auto restart = [&]() {
    s_ << z, 0, 0;
    P_.setZero();
    P_.topLeftCorner<2, 2>() = R;
    P_(2, 2) = P_(3, 3) = sq(1000);  // a ball may be rolling at up to a few m/s
    egoValid_ = true;
    rejected_ = 0;
  };
  if (!egoValid_) {
    restart();
  } else {
    Eigen::Matrix<float, 2, 4> H = Eigen::Matrix<float, 2, 4>::Zero();
    H(0, 0) = H(1, 1) = 1;
    const Eigen::Vector2f v = z - H * s_;
    const Eigen::Matrix2f S = H * P_ * H.transpose() + R;
    const Eigen::Matrix2f Si = S.inverse();
    if (v.dot(Si * v) > GATE2) {
      if (++rejected_ >= RESTART_AFTER) restart();
    } else {
      const Eigen::Matrix<float, 4, 2> K = P_ * H.transpose() * Si;
      const Eigen::Vector4f s0 = s_;
      const Eigen::Matrix4f P0 = P_;
      s_ += K * v;
      P_ = (Eigen::Matrix4f::Identity() - K * H) * P_;
      P_ = 0.5f * (P_ + P_.transpose());
      if (!s_.allFinite() || !P_.allFinite()) s_ = s0, P_ = P0;
      rejected_ = 0;
    }
  }
  egoUs_ = std::max(egoUs_, nowUs);
  egoSeenUs_ = nowUs;
  egoStampUs_ = stampUs;
  return true;
}

void BallFilter::fuseTeam(std::int64_t nowUs, std::span<const TeamBall> mates) {
  // Start from our own ego state and update once with each team-mate's (§5.6.3), each weighed
  // by its covariance (the product of the Gaussians).
  bool valid = egoValid_;
  Eigen::Vector2f m = s_.head<2>();
  Eigen::Matrix2f P = P_.topLeftCorner<2, 2>();
  std::int64_t seen = egoValid_ ? egoSeenUs_ : 0;
  for (const TeamBall& t : mates) {
    const Eigen::Vector2f z(t.x, t.y);
    Eigen::Matrix2f R;
    R << t.var[0], t.var[1], t.var[2], t.var[3];
    if (!z.allFinite() || !R.allFinite() || !(R(0, 0) > 0) || !(R(1, 1) > 0) || R.determinant() <= 0) continue;
    if (static_cast<float>(nowUs - t.seenUs) * 1e-6f > cfg_.ballTimeoutS) continue;
    if (!valid) {
      m = z, P = R, valid = true, seen = t.seenUs;
      continue;
    }
    const Eigen::Matrix2f K = P * (P + R).inverse();
    m += K * (z - m);
    P = (Eigen::Matrix2f::Identity() - K) * P;
    seen = std::max(seen, t.seenUs);
  }
  team_ = {};
  if (!valid || !m.allFinite()) return;
  team_.valid = true;
  team_.x = m.x(), team_.y = m.y();
  team_.var = {P(0, 0), P(0, 1), P(1, 0), P(1, 1)};
  if (egoValid_) team_.vx = s_[2], team_.vy = s_[3];
  team_.seenUs = seen;
}

void BallFilter::publish(const Eigen::Vector3f& pose, LocalisationState& out) const {
  out.ballRr = {};
  out.ballRr.valid = rrValid_;
  out.ballRr.x = rrX_, out.ballRr.y = rrY_;
  out.ballRr.framesSinceSeen = framesSinceSeen_;
  out.ballRr.seenUs = rrSeenUs_;
  out.ballEgo = {};
  if (egoValid_) {
    const float c = std::cos(pose[2]), s = std::sin(pose[2]);
    out.ballRr.vx = c * s_[2] + s * s_[3];
    out.ballRr.vy = -s * s_[2] + c * s_[3];
    out.ballEgo.valid = true;
    out.ballEgo.x = s_[0], out.ballEgo.y = s_[1], out.ballEgo.vx = s_[2], out.ballEgo.vy = s_[3];
    out.ballEgo.var = {P_(0, 0), P_(0, 1), P_(1, 0), P_(1, 1)};
    out.ballEgo.seenUs = egoStampUs_;
  }
  out.ballTeam = team_;
}

}  // namespace loc
