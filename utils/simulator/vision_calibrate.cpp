// vision_calibrate: measures the rendered vision pipeline's errors against ground truth, the
// figures perfect perception's noise and dropout model (PerfectVision.hpp) is fitted to.
//
// One robot in STAND at a random spot and heading on the field, its head turned at random, the
// ball at random within 5 m in front of it; after 0.4 s of settling each camera is rendered as
// in a match (SimConfig's camera noise and blur), runswift's own kinematics (from the simulated
// joint sensors) and vision (sim.ctable) run on it, and the detections are compared with
// PerfectVision's noise-free ones for the same camera: per distance bin how often a detection
// that geometry says is in view is reported, and the error of its distance and heading.
// Then sd(d) = a + b d and detect(d) = near + (far - near) d / farMm are fitted (weighted least
// squares over the bins) and printed as PerfectVisionModel initialisers.
//
//   vision_calibrate [--samples 400] [--seed 1] [--csv errors.csv]
#include <boost/program_options.hpp>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>
#include <random>

#include "PerfectVision.hpp"
#include "SimWorld.hpp"
#include "WorldSetup.hpp"
#include "perception/kinematics/Kinematics.hpp"
#include "perception/vision/ColourTable.hpp"
#include "perception/vision/Vision.hpp"
#include "utils/options.hpp"

namespace po = boost::program_options;

namespace {

constexpr double kBinMm = 1000;
constexpr int kBins = 6;

struct Stats {
  long inView[kBins] = {}, seen[kBins] = {};
  double sumD[kBins] = {}, sumD2[kBins] = {}, sumH2[kBins] = {};
  long errN[kBins] = {};
  long falsePositives = 0;
  void add(double trueD, bool detected, double errD = 0, double errH = 0) {
    const int b = std::min(kBins - 1, static_cast<int>(trueD / kBinMm));
    ++inView[b];
    if (!detected) return;
    ++seen[b];
    ++errN[b];
    sumD[b] += errD;
    sumD2[b] += errD * errD;
    sumH2[b] += errH * errH;
  }
  double sd(int b) const {
    if (errN[b] < 2) return NAN;
    const double m = sumD[b] / errN[b];
    return std::sqrt(std::max(0.0, sumD2[b] / errN[b] - m * m) + m * m);  // RMS: the bias counts too
  }
  double hsd(int b) const { return errN[b] ? std::sqrt(sumH2[b] / errN[b]) : NAN; }
};

// Weighted least squares of y = a + b x over the bins with data.
std::pair<double, double> fitLine(const std::vector<double>& x, const std::vector<double>& y,
                                  const std::vector<double>& w) {
  double sw = 0, sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (!std::isfinite(y[i]) || w[i] <= 0) continue;
    sw += w[i], sx += w[i] * x[i], sy += w[i] * y[i], sxx += w[i] * x[i] * x[i], sxy += w[i] * x[i] * y[i];
  }
  const double den = sw * sxx - sx * sx;
  if (sw <= 0) return {NAN, NAN};
  if (std::abs(den) < 1e-9) return {sy / sw, 0};
  const double b = (sw * sxy - sx * sy) / den;
  return {(sy - b * sx) / sw, b};
}

void report(const char* what, const Stats& s, double farMm) {
  std::printf("%s: false positives %ld\n", what, s.falsePositives);
  std::printf("  bin (m)   in view  detected  rate   dist RMS (mm)  heading RMS (deg)\n");
  std::vector<double> xd, yd, wd, xr, yr, wr;
  double sumH = 0, nH = 0;
  for (int b = 0; b < kBins; ++b) {
    if (!s.inView[b]) continue;
    const double rate = static_cast<double>(s.seen[b]) / s.inView[b];
    std::printf("  %d-%d     %7ld  %8ld  %5.2f  %13.0f  %17.2f\n", b, b + 1, s.inView[b], s.seen[b], rate, s.sd(b),
                s.hsd(b) * 180 / M_PI);
    const double mid = (b + 0.5) * kBinMm;
    xd.push_back(mid), yd.push_back(s.sd(b)), wd.push_back(static_cast<double>(s.errN[b]));
    xr.push_back(mid), yr.push_back(rate), wr.push_back(static_cast<double>(s.inView[b]));
    if (s.errN[b]) sumH += s.sumH2[b], nH += static_cast<double>(s.errN[b]);
  }
  const auto [a, bsd] = fitLine(xd, yd, wd);
  const auto [r0, r1] = fitLine(xr, yr, wr);
  const double near = std::clamp(r0, 0.0, 1.0), far = std::clamp(r0 + r1 * farMm, 0.0, 1.0);
  std::printf("  fit: sd = %.0f mm + %.0f mm/m; heading sd %.4f rad; detect %.2f at 0 m to %.2f at %.0f m\n",
              std::max(0.0, a), std::max(0.0, bsd * 1000), nH ? std::sqrt(sumH / nH) : NAN, near, far, farMm / 1000);
  std::printf("  as DetectionNoise: {%.0f, %.0f, %.4f, %.2f, %.2f, %.0f}\n", std::max(0.0, a), std::max(0.0, bsd * 1000),
              nH ? std::sqrt(sumH / nH) : 0.0, near, far, farMm);
}

double angleDiff(double a, double b) { return std::remainder(a - b, 2 * M_PI); }

// Each of the first numWant true objects against the reported one nearest to it in heading,
// within maxHeading (rad), among those `accept(seen, true)` allows; tally(true distance,
// matched, distance error, heading error) once per true object, in order.
template <typename Objects, typename Accept, typename Tally>
void matchByHeading(const Objects& want, int numWant, const Objects& seen, int numSeen, double maxHeading,
                    Accept accept, Tally tally) {
  for (int i = 0; i < numWant; ++i) {
    const auto& w = want[static_cast<std::size_t>(i)];
    int best = -1;
    double bestH = maxHeading;
    for (int j = 0; j < numSeen; ++j) {
      const auto& s = seen[static_cast<std::size_t>(j)];
      if (!accept(s, w)) continue;
      const double h = std::abs(angleDiff(s.rr.heading, w.rr.heading));
      if (h < bestH) best = j, bestH = h;
    }
    const double ed = best >= 0 ? seen[static_cast<std::size_t>(best)].rr.distance - w.rr.distance : 0;
    const double eh = best >= 0 ? angleDiff(seen[static_cast<std::size_t>(best)].rr.heading, w.rr.heading) : 0;
    tally(w.rr.distance, best >= 0, ed, eh);
  }
}

// Distance (mm) from a field point to the nearest painted line's centre (lines, goal boxes,
// centre circle; the penalty crosses are left out).
double toNearestLine(const sim::FieldGeometry& f, double x, double y) {
  const double L = f.length / 2, W = f.width / 2, bx = L - f.goalBoxLength, by = f.goalBoxWidth / 2;
  auto seg = [&](double ax, double ay, double cx, double cy) {
    const double dx = cx - ax, dy = cy - ay, t = std::clamp(((x - ax) * dx + (y - ay) * dy) / (dx * dx + dy * dy), 0.0, 1.0);
    return std::hypot(x - ax - t * dx, y - ay - t * dy);
  };
  double d = std::min({seg(-L, W, L, W), seg(-L, -W, L, -W), seg(-L, -W, -L, W), seg(L, -W, L, W), seg(0, -W, 0, W),
                       std::abs(std::hypot(x, y) - f.centreCircleDiameter / 2)});
  for (double sx : {-1.0, 1.0})
    d = std::min({d, seg(sx * bx, -by, sx * bx, by), seg(sx * bx, by, sx * L, by), seg(sx * bx, -by, sx * L, -by)});
  return d;
}

}  // namespace

int main(int argc, char** argv) {
  po::options_description desc("vision_calibrate options");
  desc.add_options()("help,h", "print the options and exit")(
      "samples", po::value<int>()->default_value(400), "random placements (each renders both cameras)")(
      "seed", po::value<int>()->default_value(1), "placement and camera-noise seed")(
      "config", po::value<std::string>()->default_value(sim::defaultConfigPath()), "simulator settings file (INI)")(
      "ctable", po::value<std::string>()->default_value(std::string(SIM_SOURCE_DIR) + "/config/vision/sim.ctable"),
      "colour table runswift uses in the simulator")(
      "csv", po::value<std::string>(), "also write every comparison (kind, camera, true distance, errors) here");
  sim::addSimulatorOptions(desc);
  po::variables_map vm;
  if (const auto exit = options::parseToolCommandLine("vision_calibrate", argc, argv, desc, vm)) return *exit;
  try {
    const int samples = vm["samples"].as<int>();
    if (samples < 1 || samples > 100000) throw std::invalid_argument("--samples must be 1..100000");
    sim::SimConfig config = sim::simulatorConfig(vm, sim::loadSimulatorConfig(vm["config"].as<std::string>()));
    config.camera.seed = static_cast<unsigned>(vm["seed"].as<int>());
    std::unique_ptr<std::ofstream> csv;
    if (vm.count("csv")) {
      csv = std::make_unique<std::ofstream>(vm["csv"].as<std::string>());
      if (!*csv) throw std::runtime_error(vm["csv"].as<std::string>() + ": cannot write");
      *csv << "kind,camera,true_distance_mm,detected,error_distance_mm,error_heading_rad\n";
    }
    sim::SimWorld world(config, {sim::RobotSetup{}});
    const auto table = std::make_shared<const vision::ColourTable>(vision::ColourTable::load(vm["ctable"].as<std::string>()));
    vision::Vision vision(table);
    const kinematics::Kinematics kin;
    sim::PerfectVisionModel exact;
    exact.noise = false;
    exact.maxBallMm = 1e9;
    sim::PerfectVision truth(config.field, config.ball.radius, exact, 1);
    std::mt19937 rng(static_cast<unsigned>(vm["seed"].as<int>()));
    std::uniform_real_distribution<double> U(0, 1);
    Stats ball, post, edge, line;
    vision::VisionFrame seen, want;
    for (int n = 0; n < samples; ++n) {
      const double x = -2800 + 5600 * U(rng), y = -1900 + 3800 * U(rng), th = (2 * U(rng) - 1) * M_PI;
      JointValues pose = sim::standPose(1.0f);
      pose.angles[body::Joints::HeadYaw] = static_cast<float>((2 * U(rng) - 1) * 0.7);
      pose.angles[body::Joints::HeadPitch] = static_cast<float>(-0.3 + 0.8 * U(rng));
      world.placeRobot(0, x, y, th, pose);
      const double bd = 200 + 4800 * U(rng), bh = th + pose.angles[body::Joints::HeadYaw] + (2 * U(rng) - 1) * 0.5;
      world.placeBall(x + bd * std::cos(bh), y + bd * std::sin(bh));
      for (int c = 0; c < 40; ++c) {
        world.command(0, pose);
        world.step10ms();
      }
      if (world.fallen(0)) continue;
      const kinematics::RobotGeometry geometry = kin.update(world.sensors(0));
      for (sim::Camera cam : {sim::Camera::Top, sim::Camera::Bottom}) {
        const sim::YuvFrame f = world.render(0, cam);
        vision::YuvImage im;
        im.data = f.yuyv.data();
        im.width = f.width;
        im.height = f.height;
        im.strideBytes = 2 * f.width;
        im.timestampUs = f.timestampUs;
        im.camera = cam == sim::Camera::Top ? kinematics::Camera::Top : kinematics::Camera::Bottom;
        vision.process(im, geometry.cameraOf(im.camera), seen);
        truth.detect(world, 0, cam, want);
        const char* camName = cam == sim::Camera::Top ? "top" : "bottom";
        auto row = [&](const char* kind, double d, bool det, double ed, double eh) {
          if (csv) *csv << kind << ',' << camName << ',' << d << ',' << det << ',' << ed << ',' << eh << '\n';
        };
        // The ball.
        const bool gotBall = seen.ballSeen && seen.ball.rrValid;
        if (want.ballSeen) {
          const double ed = gotBall ? seen.ball.rr.distance - want.ball.rr.distance : 0;
          const double eh = gotBall ? angleDiff(seen.ball.rr.heading, want.ball.rr.heading) : 0;
          // A detection 1 m and 20 degrees off is another object, not this ball.
          const bool match = gotBall && std::abs(ed) < 1000 + 0.3 * want.ball.rr.distance && std::abs(eh) < 0.35;
          ball.add(want.ball.rr.distance, match, ed, eh);
          row("ball", want.ball.rr.distance, match, ed, eh);
          if (gotBall && !match) ++ball.falsePositives;
        } else if (gotBall) {
          ++ball.falsePositives;
        }
        // Posts: each true one against the reported post of its colour nearest in heading.
        matchByHeading(
            want.posts, want.numPosts, seen.posts, seen.numPosts, 0.25,
            [](const vision::PostDetection& sp, const vision::PostDetection& wp) { return sp.colour == wp.colour; },
            [&](double d, bool det, double ed, double eh) {
              post.add(d, det, ed, eh);
              row("post", d, det, ed, eh);
            });
        if (seen.numPosts > want.numPosts) post.falsePositives += seen.numPosts - want.numPosts;
        // Field edges: matched by the direction of the perpendicular.
        matchByHeading(
            want.edges, want.numEdges, seen.edges, seen.numEdges, 0.3,
            [](const vision::FieldEdgeLine& se, const vision::FieldEdgeLine&) { return se.groundValid; },
            [&](double d, bool det, double ed, double eh) {
              edge.add(d, det, ed, eh);
              row("edge", d, det, ed, eh);
            });
        // Line points: each reported one, put on the field with the true pose, against the
        // nearest painted line (what localisation's point fit feels). "in view" counts the
        // reported points; "detected" the ones within 300 mm of a line.
        const sim::ObjectTruth me = world.robotTruth(0);
        for (int j = 0; j < seen.numLinePoints; ++j) {
          const RRCoord& s = seen.linePoints[static_cast<std::size_t>(j)].rr;
          const double c = std::cos(me.heading), sn = std::sin(me.heading);
          const double fx = me.x + c * s.x() - sn * s.y(), fy = me.y + sn * s.x() + c * s.y();
          const double e = toNearestLine(config.field, fx, fy);
          line.add(s.distance, e < 300, e, 0);
          row("linepoint", s.distance, e < 300, e, 0);
        }
      }
      if ((n + 1) % 50 == 0) std::fprintf(stderr, "  %d/%d placements\n", n + 1, samples);
    }
    std::printf("vision_calibrate: %d placements x 2 cameras, seed %d\n", samples, vm["seed"].as<int>());
    report("ball", ball, 4000);
    report("post", post, 6000);
    report("edge", edge, 6000);
    std::printf("(line points: 'in view' counts the reported points, 'detected' those within 300 mm of a painted "
                "line, the error is the distance to the nearest line's centre)\n");
    report("line points", line, 6000);
  } catch (const std::exception& e) {
    std::cerr << "vision_calibrate: " << e.what() << '\n';
    return 1;
  }
  return 0;
}
