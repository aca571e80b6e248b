// §5.3 the uni-modal Kalman filter of the robot's pose (x, y, theta), in two forms chosen by
// localisation.filter:
//  - Diagonal (the report): one variance per axis and no covariance; observations arrive as
//    pose observations S_obs with a variance per axis; global updates apply Eq 5.1-5.3, local
//    updates move the state with a fixed gain and leave the variance alone (§5.3).
//  - Full: an EKF with the 3x3 covariance; posts and edges update through their measurement
//    models (range-bearing, distance-to-line), so one post corrects along its circle only.
// Both run the §5.4 outlier test and keep the kidnap factor.
#pragma once

#include <Eigen/Core>

#include "perception/localisation/FieldModel.hpp"
#include "perception/localisation/LocalisationConfig.hpp"
#include "types/Odometry.hpp"

namespace loc {

enum Axis : unsigned { AX_X = 1, AX_Y = 2, AX_T = 4, AX_ALL = 7 };

struct UpdateResult {
  bool applied = false;
  bool outlier = false;
  float error = 0;  // the normalised observation error of §5.4
};

class PoseFilter {
 public:
  explicit PoseFilter(const LocalisationConfig& cfg);

  void reset(float x, float y, float theta, float sdXY, float sdTheta);
  // "Anywhere on the field, facing anywhere" (§5.5: REF_PICKUP sets the variance to the field).
  void resetUnknown();
  // The same mean, less certain: sdXY (mm) and sdTheta (rad) added in quadrature.
  void widen(float sdXY, float sdTheta);
  // §5.3 process update by an odometry difference over `cycles` 1/30 s perception cycles.
  void predict(const Odometry& delta, float cycles);

  // A pose observation of the axes in `axes` (x, y mm, theta rad), variances per axis.
  // global: Eq 5.3 shrinks the variance; local: the report's fixed gain, variance unchanged
  // (in the Full filter a local update is a normal Kalman update with the given noise).
  // outlierTest false: the Diagonal filter applies it without the §5.4 test (the field-line fit,
  // which searches only +-200 mm and +-5 deg around the estimate and so cannot be far off it).
  UpdateResult updatePose(const Eigen::Vector3f& obs, const Eigen::Vector3f& obsVar, unsigned axes, bool global,
                          bool outlierTest = true);
  // Full filter only: a post at `post` seen at distance d (mm), heading h (rad).
  UpdateResult updatePost(const field::Point& post, float d, float h, float varD, float varH);
  // Full filter only: the field edge `e` seen with its perpendicular at (d, phi).
  UpdateResult updateEdge(const EdgeLine& e, float d, float phi, float varD, float varH);
  // The normalised error a post observation would have (for choosing among candidates).
  float postError(const field::Point& post, float d, float h, float varD, float varH) const;

  // The same pose in the field frame of the other end: (x, y, theta) -> (-x, -y, theta + pi),
  // the covariance turned with it (the ends changed, the robot did not move).
  void mirror();

  // Keeps the mean within |x| <= halfX, |y| <= halfY: a robot is never off the carpet, and an
  // update with a field-sized variance must not throw the estimate there.
  void clampTo(float halfX, float halfY);

  bool full() const { return full_; }
  const Eigen::Vector3f& mean() const { return x_; }
  const Eigen::Matrix3f& cov() const { return P_; }
  float kidnapFactor() const { return kidnap_; }
  void setKidnapFactor(float k) { kidnap_ = k; }

 private:
  template <int M>
  UpdateResult kalman(const Eigen::Matrix<float, M, 1>& innovation, const Eigen::Matrix<float, M, 3>& H,
                      const Eigen::Matrix<float, M, M>& R);
  void noteError(float e);
  bool rejectedAsOutlier(UpdateResult& r);
  template <typename Update>
  void guarded(Update update);
  // A post's innovation (seen minus expected distance and heading) and its Jacobian.
  void postModel(const field::Point& post, float d, float h, Eigen::Vector2f& v, Eigen::Matrix<float, 2, 3>& H) const;

  const LocalisationConfig& cfg_;
  bool full_;
  Eigen::Vector3f x_ = Eigen::Vector3f::Zero();
  Eigen::Matrix3f P_ = Eigen::Matrix3f::Identity();
  float kidnap_ = 0.01f;
};

}  // namespace loc
