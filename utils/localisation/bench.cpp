// loc_bench: chapter 5's filters on a synthetic tour, with figures.
//   loc_bench [--frames N] [--seed S]
// For each filter (Diagonal = the report's, Full = EKF) and each noise level (off, on) a robot
// walks a loop round the field with a head scan, seeing what Synth.hpp constructs (posts,
// field edges, line points) through noisy odometry; it is kidnapped once (carried 2 m and
// turned) half-way. Prints the pose error after the first convergence (RMSE, p95, max), the
// recovery time after the kidnap, and the time per frame of Localiser::tick in Kalman mode and
// of the particle filter's frames (p50, p99), on this machine. Not a test: nothing is asserted.
#include <algorithm>
#include <boost/program_options.hpp>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "Synth.hpp"
#include "perception/localisation/Localiser.hpp"
#include "utils/options.hpp"

namespace {

double percentile(std::vector<double> v, double p) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<std::size_t>(p * static_cast<double>(v.size())))];
}

struct Result {
  double rmse = 0, headRmse = 0, p95 = 0, max = 0, converge = -1, recover = -1;
  std::vector<double> kfUs, pfUs;
};

Result tour(bool full, bool noisy, int frames, unsigned seed) {
  loc::LocalisationConfig cfg;
  cfg.fullCovariance = full;
  const loc::FieldModel field(cfg);
  synth::Scene scene(field, seed);
  std::mt19937 rng(seed + 100);
  std::normal_distribution<float> n01(0, 1);
  loc::Localiser l(cfg);
  loc::LocalisationState out;
  // A loop through these waypoints at 200 mm/s, 30 frames per second.
  const float wp[][2] = {{-2200, -1400}, {2200, -1400}, {2200, 1400}, {0, 0}, {-2200, 1400}};
  synth::Pose truth{-2200, -1400, 0};
  std::size_t target = 1;
  Odometry odo{};
  Result r;
  std::vector<double> err, herr;
  const int kidnapAt = frames / 2;
  std::int64_t t = 0, kidnapUs = -1;
  bool converged = false;
  for (int i = 0; i < frames; ++i) {
    t += 33333;
    // Walk: turn towards the waypoint, then forward.
    const float dx = wp[target][0] - truth.x, dy = wp[target][1] - truth.y;
    if (std::hypot(dx, dy) < 150) target = (target + 1) % 5;
    const float want = units::normaliseAngle(std::atan2(dy, dx) - truth.theta);
    const float turn = std::clamp(want, -0.03f, 0.03f);
    const float fwd = std::abs(want) < 0.5f ? 200.0f / 30 : 0;
    truth.theta = units::normaliseAngle(truth.theta + turn);
    truth.x += fwd * std::cos(truth.theta);
    truth.y += fwd * std::sin(truth.theta);
    // Odometry: 10% slip and noise when noisy (§6.8.1's slip factors are no better).
    const float slip = noisy ? 0.9f : 1.0f;
    odo.forward += fwd * slip + (noisy ? 0.5f * n01(rng) : 0);
    odo.left += noisy ? 0.5f * n01(rng) : 0;
    odo.turn += turn * slip + (noisy ? 0.002f * n01(rng) : 0);
    if (i == kidnapAt) {  // carried 2 m and turned 90 degrees
      truth.x = std::clamp(truth.x + (truth.x > 0 ? -2000.0f : 2000.0f), -2500.0f, 2500.0f);
      truth.theta = units::normaliseAngle(truth.theta + units::PI / 2);
      kidnapUs = t;
    }
    synth::View v;
    v.headYaw = units::deg2rad(60) * std::sin(static_cast<float>(t) * 1e-6f * 2 * units::PI / 4);  // 4 s scan
    if (noisy) v.noiseMm = 60, v.noiseRad = units::deg2rad(1.5f);
    vision::VisionFrame f = scene.frame(truth, v, t);
    if (noisy && i % 25 == 0 && f.numPosts < 2) {  // a false post now and then
      f.posts[static_cast<std::size_t>(f.numPosts)] = {};
      f.posts[static_cast<std::size_t>(f.numPosts)].colour = vision::Yellow;
      f.posts[static_cast<std::size_t>(f.numPosts)].rr.distance = 1500;
      f.posts[static_cast<std::size_t>(f.numPosts)].rr.var = {150 * 150, 0, 0, 0.0004f};
      ++f.numPosts;
    }
    loc::LocalisationInput in;
    in.nowUs = t;
    in.odometry = odo;
    in.footPressureKg = 4;
    in.frame = &f;
    const bool pfBefore = l.particles().active();
    const auto t0 = std::chrono::steady_clock::now();
    l.tick(in, out);
    const double us = std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count();
    (pfBefore || l.particles().active() ? r.pfUs : r.kfUs).push_back(us);
    const float e = std::hypot(out.pose.x - truth.x, out.pose.y - truth.y);
    const float he = std::abs(units::normaliseAngle(out.pose.theta - truth.theta));
    if (!converged && out.mode == loc::Mode::Kalman && e < 300) {
      converged = true;
      r.converge = static_cast<double>(t) * 1e-6;
    }
    if (kidnapUs >= 0 && r.recover < 0 && t > kidnapUs && out.mode == loc::Mode::Kalman && e < 300 &&
        he < units::deg2rad(10))
      r.recover = static_cast<double>(t - kidnapUs) * 1e-6;
    // Error statistics after the first convergence, excluding the 5 s after the kidnap.
    const bool inKidnap = kidnapUs >= 0 && t >= kidnapUs && t < kidnapUs + 5'000'000;
    if (converged && !inKidnap) err.push_back(e), herr.push_back(he);
  }
  double s = 0, hs = 0;
  for (std::size_t i = 0; i < err.size(); ++i) s += err[i] * err[i], hs += herr[i] * herr[i];
  if (!err.empty()) {
    r.rmse = std::sqrt(s / static_cast<double>(err.size()));
    r.headRmse = units::rad2deg(static_cast<float>(std::sqrt(hs / static_cast<double>(err.size()))));
    r.p95 = percentile(err, 0.95);
    r.max = *std::max_element(err.begin(), err.end());
  }
  return r;
}

}  // namespace

int main(int argc, char** argv) {
  namespace po = boost::program_options;
  po::options_description desc("loc_bench [options]");
  desc.add_options()("help,h", "this help")
      ("frames", po::value<int>()->default_value(9000), "frames of the tour (9000: 5 minutes at 30 Hz)")
      ("seed", po::value<unsigned>()->default_value(1u), "random seed of the tour's noise");
  po::variables_map vm;
  if (const auto exit = options::parseToolCommandLine("loc_bench", argc, argv, desc, vm)) return *exit;
  const int frames = vm["frames"].as<int>();
  const unsigned seed = vm["seed"].as<unsigned>();
  if (frames < 100) {
    std::fprintf(stderr, "loc_bench: --frames must be at least 100\n");
    return 2;
  }
  std::printf("synthetic tour: %d frames (%.0f s at 30 Hz), seed %u, kidnap (2 m, 90 deg) at half time\n", frames,
              frames / 30.0, seed);
  std::printf("%-8s %-5s %9s %9s %8s %8s %9s %9s %8s %8s %8s %8s\n", "filter", "noise", "rmse_mm", "head_deg",
              "p95_mm", "max_mm", "conv_s", "recov_s", "kf_p50", "kf_p99", "pf_p50", "pf_p99");
  for (bool full : {false, true})
    for (bool noisy : {false, true}) {
      const Result r = tour(full, noisy, frames, seed);
      std::printf("%-8s %-5s %9.1f %9.2f %8.1f %8.1f %9.2f %9.2f %8.1f %8.1f %8.1f %8.1f\n", full ? "Full" : "Diagonal",
                  noisy ? "on" : "off", r.rmse, r.headRmse, r.p95, r.max, r.converge, r.recover,
                  percentile(r.kfUs, 0.5), percentile(r.kfUs, 0.99), percentile(r.pfUs, 0.5), percentile(r.pfUs, 0.99));
    }
  std::printf("times in microseconds per frame (Localiser::tick: Kalman mode / particle-filter mode)\n");
  return 0;
}
