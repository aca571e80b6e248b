#include "perception/localisation/PoseFilter.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

#include "types/Coords.hpp"

namespace loc {

namespace {
constexpr float FULL_FIELD_SD_MM = 9000;   // "anywhere on the field"
constexpr float ANY_HEADING_SD = 2 * units::PI;
float sq(float v) { return v * v; }
}  // namespace

PoseFilter::PoseFilter(const LocalisationConfig& cfg) : cfg_(cfg), full_(cfg.fullCovariance) { resetUnknown(); }

void PoseFilter::reset(float x, float y, float theta, float sdXY, float sdTheta) {
  x_ = {x, y, units::normaliseAngle(theta)};
  P_ = Eigen::Vector3f(sq(sdXY), sq(sdXY), sq(sdTheta)).asDiagonal();
}

void PoseFilter::resetUnknown() {
  P_ = Eigen::Vector3f(sq(FULL_FIELD_SD_MM), sq(FULL_FIELD_SD_MM), sq(ANY_HEADING_SD)).asDiagonal();
}

void PoseFilter::widen(float sdXY, float sdTheta) {
  if (!std::isfinite(sdXY) || !std::isfinite(sdTheta)) return;
  P_ += Eigen::Vector3f(sq(sdXY), sq(sdXY), sq(sdTheta)).asDiagonal();
}

void PoseFilter::predict(const Odometry& d, float cycles) {
  if (!std::isfinite(d.forward) || !std::isfinite(d.left) || !std::isfinite(d.turn) || !std::isfinite(cycles)) return;
  cycles = std::clamp(cycles, 0.0f, 300.0f);
  const float c = std::cos(x_[2]), s = std::sin(x_[2]);
  // [C] process update: the odometry step turned into the field frame.
  x_[0] += d.forward * c - d.left * s;
  x_[1] += d.forward * s + d.left * c;
  x_[2] = units::normaliseAngle(x_[2] + d.turn);
  const float moved = std::abs(d.forward) + std::abs(d.left);
  if (!full_) {
    // §5.3 [C]: the standard deviations grow by a quarter of the step plus a constant.
    const float sdXY = cfg_.odomFrac * moved + cfg_.baseSdMm * cycles;
    const float sdT = cfg_.turnFrac * std::abs(d.turn) + units::deg2rad(cfg_.baseSdDeg) * cycles;
    for (int i = 0; i < 2; ++i) P_(i, i) = sq(std::sqrt(P_(i, i)) + sdXY);
    P_(2, 2) = sq(std::sqrt(P_(2, 2)) + sdT);
    return;
  }
  // EKF: P = F P F' + Q with F the motion model's Jacobian (heading moves the step).
  Eigen::Matrix3f F = Eigen::Matrix3f::Identity();
  F(0, 2) = -d.forward * s - d.left * c;
  F(1, 2) = d.forward * c - d.left * s;
  const float qXY = sq(cfg_.odomFrac * moved) + sq(cfg_.ekfBaseSdMm) * cycles;
  const float qT = sq(cfg_.turnFrac * d.turn) + sq(units::deg2rad(cfg_.ekfBaseSdDeg)) * cycles;
  P_ = F * P_ * F.transpose();
  P_(0, 0) += qXY;
  P_(1, 1) += qXY;
  P_(2, 2) += qT;
}

void PoseFilter::mirror() {
  x_[0] = -x_[0];
  x_[1] = -x_[1];
  x_[2] = units::normaliseAngle(x_[2] + units::PI);
  // J = diag(-1, -1, 1): the x-theta and y-theta covariances change sign, x-y does not.
  const Eigen::Matrix3f J = Eigen::Vector3f(-1, -1, 1).asDiagonal();
  P_ = J * P_ * J.transpose();
}

void PoseFilter::clampTo(float halfX, float halfY) {
  x_[0] = std::clamp(x_[0], -halfX, halfX);
  x_[1] = std::clamp(x_[1], -halfY, halfY);
}

void PoseFilter::noteError(float e) {
  // §5.4: kidnapFactor = 0.9 kidnapFactor + 0.1 observationError. One wild observation adds at
  // most kidnapClip / 10, so a single false post cannot trigger the particle filter alone.
  kidnap_ = 0.9f * kidnap_ + 0.1f * std::min(e, cfg_.kidnapClip);
}

// §5.4: a tested observation's error feeds the kidnap factor; beyond the gate it is an outlier
// and changes nothing.
bool PoseFilter::rejectedAsOutlier(UpdateResult& r) {
  noteError(r.error);
  r.outlier = r.error > cfg_.outlierGate;
  return r.outlier;
}

// Runs an update of the mean and covariance; one that leaves them non-finite or not positive
// is undone. The heading stays normalised and the covariance symmetric.
template <typename Update>
void PoseFilter::guarded(Update update) {
  const Eigen::Vector3f x0 = x_;
  const Eigen::Matrix3f P0 = P_;
  update();
  if (!x_.allFinite() || !P_.allFinite() || P_(0, 0) <= 0 || P_(1, 1) <= 0 || P_(2, 2) <= 0) {
    x_ = x0;
    P_ = P0;
  }
  x_[2] = units::normaliseAngle(x_[2]);
  P_ = 0.5f * (P_ + P_.transpose());
}

UpdateResult PoseFilter::updatePose(const Eigen::Vector3f& obs, const Eigen::Vector3f& obsVar, unsigned axes,
                                    bool global, bool outlierTest) {
  UpdateResult r;
  if (!obs.allFinite() || !obsVar.allFinite() || (obsVar.array() <= 0).any() || !(axes & AX_ALL)) return r;
  Eigen::Vector3f innov = obs - x_;
  innov[2] = units::normaliseAngle(innov[2]);
  if (!full_) {
    // §5.4 distance-to-mean test, per axis: sqrt((state - obs)^2 / obs_var) > 2 is an outlier.
    for (int i = 0; i < 3; ++i)
      if (axes & (1u << i)) r.error = std::max(r.error, std::abs(innov[i]) / std::sqrt(obsVar[i]));
    if (outlierTest && rejectedAsOutlier(r)) return r;
    const float prior[3] = {sq(cfg_.localPriorSdMm), sq(cfg_.localPriorSdMm), sq(units::deg2rad(cfg_.localPriorSdDeg))};
    guarded([&] {
      for (int i = 0; i < 3; ++i) {
        if (!(axes & (1u << i))) continue;
        // Eq 5.1 (global) or the fixed local gain; Eq 5.2 the state; Eq 5.3 (1 - k) var_{t-1}.
        const float k = global ? P_(i, i) / (P_(i, i) + obsVar[i]) : prior[i] / (prior[i] + obsVar[i]);
        x_[i] += k * innov[i];
        if (global) P_(i, i) *= 1 - k;
      }
    });
    r.applied = true;
    return r;
  }
  // Full filter: the observed axes as a direct measurement of the state.
  int m = 0;
  int rows[3];
  for (int i = 0; i < 3; ++i)
    if (axes & (1u << i)) rows[m++] = i;
  auto run = [&]<int M>() {
    Eigen::Matrix<float, M, 1> v;
    Eigen::Matrix<float, M, 3> H = Eigen::Matrix<float, M, 3>::Zero();
    Eigen::Matrix<float, M, M> R = Eigen::Matrix<float, M, M>::Zero();
    for (int j = 0; j < M; ++j) {
      v[j] = innov[rows[j]];
      H(j, rows[j]) = 1;
      R(j, j) = obsVar[rows[j]];
    }
    return kalman<M>(v, H, R);
  };
  if (m == 1) return run.template operator()<1>();
  if (m == 2) return run.template operator()<2>();
  return run.template operator()<3>();
}

template <int M>
UpdateResult PoseFilter::kalman(const Eigen::Matrix<float, M, 1>& v, const Eigen::Matrix<float, M, 3>& H,
                                const Eigen::Matrix<float, M, M>& R) {
  UpdateResult r;
  const Eigen::Matrix<float, M, M> S = H * P_ * H.transpose() + R;
  const Eigen::Matrix<float, M, M> Si = S.inverse();
  const float d2 = v.dot(Si * v);
  if (!std::isfinite(d2)) return r;
  // §5.4 in the EKF's terms: the innovation's Mahalanobis distance per measured dimension.
  r.error = std::sqrt(std::max(0.0f, d2) / static_cast<float>(M));
  if (rejectedAsOutlier(r)) return r;
  guarded([&] {
    const Eigen::Matrix<float, 3, M> K = P_ * H.transpose() * Si;
    x_ += K * v;
    // Joseph form: stays symmetric positive definite in float.
    const Eigen::Matrix3f IKH = Eigen::Matrix3f::Identity() - K * H;
    P_ = IKH * P_ * IKH.transpose() + K * R * K.transpose();
  });
  r.applied = true;
  return r;
}

void PoseFilter::postModel(const field::Point& post, float d, float h, Eigen::Vector2f& v,
                           Eigen::Matrix<float, 2, 3>& H) const {
  const float dx = post.x - x_[0], dy = post.y - x_[1];
  const float r2 = std::max(dx * dx + dy * dy, 1.0f), r = std::sqrt(r2);
  v = Eigen::Vector2f(d - r, units::normaliseAngle(h - (std::atan2(dy, dx) - x_[2])));
  H << -dx / r, -dy / r, 0, dy / r2, -dx / r2, -1;
}

float PoseFilter::postError(const field::Point& post, float d, float h, float varD, float varH) const {
  Eigen::Vector2f v;
  Eigen::Matrix<float, 2, 3> H;
  postModel(post, d, h, v, H);
  Eigen::Matrix2f S = H * P_ * H.transpose();
  S(0, 0) += varD;
  S(1, 1) += varH;
  return std::sqrt(std::max(0.0f, v.dot(S.inverse() * v)) / 2);
}

UpdateResult PoseFilter::updatePost(const field::Point& post, float d, float h, float varD, float varH) {
  if (!std::isfinite(d) || !std::isfinite(h) || !(varD > 0) || !(varH > 0)) return {};
  Eigen::Vector2f v;
  Eigen::Matrix<float, 2, 3> H;
  postModel(post, d, h, v, H);
  return kalman<2>(v, H, Eigen::Vector2f(varD, varH).asDiagonal());
}

UpdateResult PoseFilter::updateEdge(const EdgeLine& e, float d, float phi, float varD, float varH) {
  if (!std::isfinite(d) || !std::isfinite(phi) || !(varD > 0) || !(varH > 0)) return {};
  // d = c - n . p and phi = normal - theta: linear in the state.
  Eigen::Vector2f v(d - e.distance(x_[0], x_[1]), units::normaliseAngle(phi - (e.normal - x_[2])));
  Eigen::Matrix<float, 2, 3> H;
  H << -e.nx, -e.ny, 0, 0, 0, -1;
  return kalman<2>(v, H, Eigen::Vector2f(varD, varH).asDiagonal());
}

}  // namespace loc
