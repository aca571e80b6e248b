// kinematics_benchmark: time per full per-frame kinematics update (FK, robot-relative frame,
// both cameras with horizon and body exclusion, CoM), per Perception kinematics stage cycle in
// each kinematics.torso mode (joint history look-up, tilt filter, geometry), and per leg IK
// call, on random standing poses. Prints figures; asserts nothing (speed goals are read, not
// tested).
//
//   kinematics_benchmark [--iterations N]   (default 20000)
#include <boost/program_options.hpp>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <vector>

#include "perception/PerceptionStages.hpp"
#include "perception/kinematics/BodyExclusion.hpp"
#include "utils/options.hpp"
#include "perception/kinematics/ForwardKinematics.hpp"
#include "perception/kinematics/Kinematics.hpp"
#include "perception/kinematics/LegIK.hpp"
#include "utils/time.hpp"

using namespace kinematics;
using J = body::Joints::JointCode;

namespace {

double nowUs() { return static_cast<double>(rstime::nowNs()) / 1e3; }

volatile float sink = 0;  // keeps the optimiser from dropping the work

JointAngles randomPose(std::mt19937& rng) {
  std::uniform_real_distribution<float> u(-1, 1);
  JointAngles q{};
  q[J::HeadYaw] = 1.5f * u(rng);
  q[J::HeadPitch] = 0.1f + 0.4f * u(rng);
  for (auto [h, k, a] : {std::array{J::LHipPitch, J::LKneePitch, J::LAnklePitch},
                         std::array{J::RHipPitch, J::RKneePitch, J::RAnklePitch}}) {
    q[h] = -0.5f + 0.2f * u(rng);
    q[k] = 1.0f + 0.2f * u(rng);
    q[a] = -0.5f + 0.2f * u(rng);
  }
  q[J::LShoulderPitch] = q[J::RShoulderPitch] = 1.5f + 0.3f * u(rng);
  q[J::LShoulderRoll] = 0.2f;
  q[J::RShoulderRoll] = -0.2f;
  return q;
}

template <typename F>
double timePerCall(int n, F&& f) {
  f(0);  // warm up
  const double t0 = nowUs();
  for (int i = 0; i < n; ++i) f(i);
  return (nowUs() - t0) / n;
}

}  // namespace

int main(int argc, char** argv) {
  namespace po = boost::program_options;
  po::options_description desc("kinematics_benchmark [options]");
  desc.add_options()("help,h", "this help")
      ("iterations", po::value<int>()->default_value(20000), "calls timed per figure");
  po::variables_map vm;
  if (const auto exit = options::parseToolCommandLine("kinematics_benchmark", argc, argv, desc, vm)) return *exit;
  const int n = vm["iterations"].as<int>();
  if (n <= 0) {
    std::fprintf(stderr, "kinematics_benchmark: --iterations must be a positive number, not %d\n", n);
    return 2;
  }
  std::mt19937 rng(1);
  std::vector<JointAngles> poses(256);
  for (auto& p : poses) p = randomPose(rng);

  const Kinematics k;
  RobotGeometry g;
  const double update = timePerCall(n, [&](int i) {
    k.update(poses[i & 255], i & 1 ? SupportFoot::Left : SupportFoot::Right, g);
    sink = sink + g.camera[0].horizon.leftRow + g.camera[1].bodyRow[320];
  });
  const double fk = timePerCall(n, [&](int i) {
    const BodyPose b = forwardKinematics(poses[i & 255]);
    sink = sink + static_cast<float>(b.sole[0].translation().z());
  });
  // The Perception thread's stage as it runs each frame: the frame's joints and IMU angles from
  // the joint history (one pose a 10 ms Motion tick), the support foot, the tilt, the geometry.
  const auto stageCycle = [&](TorsoTilt mode) {
    KinematicsConfig config;
    config.torsoTilt = mode;
    stage::Kinematics st(config);
    PerceptionCycle c;
    std::uniform_real_distribution<float> sway(-0.03f, 0.03f);
    for (int i = 0; i < 64; ++i)
      c.motion.jointHistory.push(1'000'000 + 10'000 * i, poses[i & 255], sway(rng), sway(rng));
    return timePerCall(n, [&](int i) {
      c.frame.timestampUs = 1'000'000 + 10'000 * (i & 63) - 1000 * config.jointDelayMs;
      c.motion.sensors.sensors[body::Sensors::LFootFsrFrontLeft] = static_cast<float>(i & 1);
      st.run(c);
      sink = sink + c.perception.geometry.camera[0].horizon.leftRow;
    });
  };
  const double stageLegs = stageCycle(TorsoTilt::Legs);
  const double stageImu = stageCycle(TorsoTilt::Imu);
  const double stageFused = stageCycle(TorsoTilt::Fused);
  const BodyPose body = forwardKinematics(poses[0]);
  CameraGeometry cam = g.camera[1];
  const double exclusion = timePerCall(n, [&](int i) {
    cam.bodyRow.fill(480);
    projectBody(body, body.cameraOf(i & 1 ? Camera::Top : Camera::Bottom), cam);
    sink = sink + cam.bodyRow[100];
  });
  const double projection = timePerCall(n * 10, [&](int i) {
    const auto p = g.camera[1].pixelToPlane(static_cast<float>(i % 640), 300.0f + static_cast<float>(i % 180));
    if (p) {
      const auto px = g.camera[1].robotToPixel(*p);
      sink = sink + (px ? px->u : 0.0f);
    }
  });

  // IK targets: soles of random in-limit legs (reachable), plus walk-like pairs.
  std::vector<Eigen::Isometry3d> targets(256), rights(256);
  for (int i = 0; i < 256; ++i) {
    JointAngles q = poses[i];
    q[J::LHipYawPitch] = std::uniform_real_distribution<float>(-0.4f, 0.1f)(rng);
    targets[i] = soleInTorso(Side::Left, legAngles(Side::Left, q));
    rights[i] = soleInTorso(Side::Right, legAngles(Side::Right, q));
  }
  int failures = 0;
  const double ik = timePerCall(n, [&](int i) {
    const LegIKResult r = solveLeg(Side::Left, targets[i & 255]);
    failures += !r.ok();
    sink = sink + static_cast<float>(r.solutions[0].kneePitch);
  });
  const double ikFixed = timePerCall(n, [&](int i) {
    const LegIKResult r = solveLegWithHipYawPitch(Side::Left, targets[i & 255], -0.1);
    sink = sink + static_cast<float>(r.solutions[0].kneePitch);
  });
  int iterations = 0;
  const double ikBoth = timePerCall(n, [&](int i) {
    const LegsIKResult r = solveLegs(targets[i & 255], rights[i & 255]);
    failures += !r.ok();
    iterations += r.iterations;
    sink = sink + static_cast<float>(r.hipYawPitch);
  });

  // Walk-like targets: feet flat, yawed apart by a turn, which one motor cannot give exactly.
  std::vector<std::pair<Eigen::Isometry3d, Eigen::Isometry3d>> walk(256);
  std::uniform_real_distribution<double> fwd(-40, 40), turn(-0.5, 0.5), lift(0, 20);
  for (auto& [l, r] : walk) {
    const double t = turn(rng);
    l = Eigen::Isometry3d::Identity();
    r = Eigen::Isometry3d::Identity();
    l.translation() = Eigen::Vector3d(fwd(rng), 55, -300 + lift(rng));
    r.translation() = Eigen::Vector3d(fwd(rng), -55, -300);
    l.linear() = rotZ(t / 2);
    r.linear() = rotZ(-t / 2);
  }
  int walkIterations = 0;
  const double ikWalk = timePerCall(n, [&](int i) {
    const LegsIKResult r = solveLegs(walk[i & 255].first, walk[i & 255].second);
    failures += !r.ok();
    walkIterations += r.iterations;
    sink = sink + static_cast<float>(r.hipYawPitch);
  });

  std::printf("kinematics_benchmark: %d iterations, one core\n", n);
  std::printf("  full kinematics update (FK, robot frame, 2 cameras, horizon, body exclusion, CoM): %8.2f us\n", update);
  std::printf("    of which forward kinematics of all links:                                     %8.2f us\n", fk);
  std::printf("    of which body exclusion, one camera:                                          %8.2f us\n", exclusion);
  std::printf("  Perception kinematics stage cycle, kinematics.torso=legs:                          %8.2f us\n", stageLegs);
  std::printf("  Perception kinematics stage cycle, kinematics.torso=imu:                           %8.2f us\n", stageImu);
  std::printf("  Perception kinematics stage cycle, kinematics.torso=fused (the default):           %8.2f us\n", stageFused);
  std::printf("  pixel -> ground -> pixel, one point:                                              %8.3f us\n", projection);
  std::printf("  leg IK, one leg, 6-D target (closed form):                                        %8.2f us\n", ik);
  std::printf("  leg IK, one leg, HipYawPitch given (closed form):                                 %8.2f us\n", ikFixed);
  std::printf("  leg IK, both legs, shared HipYawPitch (iterated, %.2f iterations on average):      %8.2f us\n",
              static_cast<double>(iterations) / (n + 1), ikBoth);
  std::printf("  leg IK, both legs, walk-like turning targets (%.2f iterations on average):         %8.2f us\n",
              static_cast<double>(walkIterations) / (n + 1), ikWalk);
  if (failures) std::printf("  (%d IK calls reported unreachable targets)\n", failures);
  return 0;
}
