// The optional camera realism (issue 4): noise, blur while the head moves, brightness drift.
// Off by default, where the renderer is exactly repeatable.
#include <gtest/gtest.h>

#include <cmath>

#include "SimTestWorld.hpp"

namespace J = body::Joints;

namespace {

double meanY(const sim::YuvFrame& f) {
  double s = 0;
  for (std::size_t i = 0; i < f.yuyv.size(); i += 2) s += f.yuyv[i];
  return s / (f.yuyv.size() / 2);
}

// Sum of horizontal luminance steps: high for sharp vertical edges (goal posts, lines).
double sharpness(const sim::YuvFrame& f) {
  double s = 0;
  for (int y = 0; y < f.height; ++y)
    for (int x = 0; x + 1 < f.width; ++x) {
      std::uint8_t a, b, u, v;
      f.pixel(x, y, a, u, v);
      f.pixel(x + 1, y, b, u, v);
      s += std::abs(a - b);
    }
  return s;
}

std::vector<sim::RobotSetup> facingTheGoal() { return {simtest::standingAt(0, 0, 0)}; }

}  // namespace

TEST(CameraEffects, OffByDefaultFramesRepeatExactly) {
  sim::SimWorld w(simtest::config(), facingTheGoal());
  simtest::hold(w, 0, sim::standPose(1.0f), 0.3);
  const sim::YuvFrame a = w.render(0, sim::Camera::Top);
  const sim::YuvFrame b = w.render(0, sim::Camera::Top);
  EXPECT_EQ(a.yuyv, b.yuyv);
}

TEST(CameraEffects, NoiseHasTheConfiguredSpread) {
  sim::SimConfig c = simtest::config();
  c.camera.noiseSigma = 4;
  sim::SimWorld w(c, facingTheGoal());
  simtest::hold(w, 0, sim::standPose(1.0f), 0.3);
  const sim::YuvFrame a = w.render(0, sim::Camera::Top);
  const sim::YuvFrame b = w.render(0, sim::Camera::Top);
  double sum = 0, sum2 = 0;
  int n = 0;
  for (std::size_t i = 0; i < a.yuyv.size(); ++i) {
    if (a.yuyv[i] < 20 || a.yuyv[i] > 235) continue;  // clipped near the ends of the range
    const double d = static_cast<double>(a.yuyv[i]) - b.yuyv[i];
    sum += d, sum2 += d * d, ++n;
  }
  const double sd = std::sqrt(sum2 / n - (sum / n) * (sum / n));
  EXPECT_NEAR(sd, 4 * std::sqrt(2.0), 1.0);  // the difference of two noisy frames
}

TEST(CameraEffects, BlurOnlyWhileTheHeadTurns) {
  sim::SimConfig sharpConfig = simtest::config();
  sim::SimConfig blurConfig = sharpConfig;
  blurConfig.camera.blurExposure = 0.01;
  sim::SimWorld sharp(sharpConfig, facingTheGoal());
  sim::SimWorld blurred(blurConfig, facingTheGoal());
  JointValues pose = sim::standPose(1.0f);
  pose.angles[J::HeadPitch] = 0.2f;
  simtest::hold(sharp, 0, pose, 0.5);
  simtest::hold(blurred, 0, pose, 0.5);
  // Head still: the same picture.
  EXPECT_EQ(sharp.render(0, sim::Camera::Top).yuyv, blurred.render(0, sim::Camera::Top).yuyv);
  // Head sweeping sideways at the motor's top speed: the image smears.
  pose.angles[J::HeadYaw] = 1.0f;
  simtest::hold(sharp, 0, pose, 0.05);
  simtest::hold(blurred, 0, pose, 0.05);
  const double s = sharpness(sharp.render(0, sim::Camera::Top));
  const double b = sharpness(blurred.render(0, sim::Camera::Top));
  EXPECT_LT(b, 0.7 * s) << "sharp " << s << " blurred " << b;
}

TEST(CameraEffects, BrightnessDrifts) {
  sim::SimConfig c = simtest::config();
  c.camera.brightnessDrift = 0.05;
  sim::SimWorld w(c, facingTheGoal());
  simtest::hold(w, 0, sim::standPose(1.0f), 0.3);
  double lo = 1e9, hi = 0;
  for (int i = 0; i < 30; ++i) {
    const double m = meanY(w.render(0, sim::Camera::Top));
    lo = std::min(lo, m), hi = std::max(hi, m);
  }
  EXPECT_GT(hi - lo, 3.0);  // grey levels of mean brightness over 30 frames
}
