// loc_eval: runswift's logged estimates (localisation.logfile) against the simulator's ground
// truth (simulator --truth), with a picture.
//   loc_eval --truth T.csv --estimates E.csv [--robot 0] [--png out.png] [--putdown S] [--offset S]
// The estimates carry the DCM clock, which the simulator starts at 1 s and runs through its
// start-up cycles (Simulation.hpp: DCM time = 1 s + 10 ms x start-up cycles + scenario time);
// That offset is taken off them: the truth file's dcm_offset_us line (GroundTruth.hpp) says it
// exactly; --offset S overrides it (default 1.0 s for files without the line).
// Prints the time to the first convergence (first estimate within 300 mm and 10 deg of the truth
// with the Kalman filter in charge), then over every later estimate the position RMSE, p95 and
// max, the heading RMSE; with --putdown S (the simulated second a kidnapped robot was put down)
// the recovery time to within 300 mm and 10 deg; the ego ball's error by its true distance; and
// draws the field with the true (green) and estimated (red) paths.
#include <algorithm>
#include <boost/program_options.hpp>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <optional>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "GroundTruth.hpp"
#include "utils/options.hpp"
#include "types/Coords.hpp"
#include "types/FieldGeometry.hpp"

namespace {

struct Estimate {
  std::int64_t timeUs = 0;
  double x = 0, y = 0, theta = 0;
  int mode = 1;
  bool ballValid = false;
  double bx = 0, by = 0;
  std::int64_t ballSeenUs = 0;
};

std::vector<Estimate> readEstimates(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("loc_eval: cannot read '" + path + "'");
  std::string line;
  std::map<std::string, int> col;
  std::vector<Estimate> out;
  int lineNo = 0;
  while (std::getline(in, line)) {
    ++lineNo;
    std::vector<std::string> f;
    std::stringstream ss(line);
    for (std::string c; std::getline(ss, c, ',');) f.push_back(c);
    if (f.empty()) continue;
    if (f[0] == "time_us") {  // the header (again after a restart of the module)
      for (int i = 0; i < static_cast<int>(f.size()); ++i) col[f[static_cast<std::size_t>(i)]] = i;
      continue;
    }
    if (col.empty()) throw std::runtime_error(path + ":" + std::to_string(lineNo) + ": no header line");
    auto get = [&](const char* name) {
      const auto it = col.find(name);
      if (it == col.end() || it->second >= static_cast<int>(f.size()))
        throw std::runtime_error(path + ":" + std::to_string(lineNo) + ": no column '" + name + "'");
      return std::stod(f[static_cast<std::size_t>(it->second)]);
    };
    Estimate e;
    e.timeUs = static_cast<std::int64_t>(get("time_us"));
    e.x = get("x_mm"), e.y = get("y_mm"), e.theta = get("theta_rad");
    e.mode = static_cast<int>(get("mode"));
    e.ballValid = get("ball_valid") != 0;
    e.bx = get("ball_x"), e.by = get("ball_y");
    e.ballSeenUs = static_cast<std::int64_t>(get("ball_seen_us"));
    out.push_back(e);
  }
  return out;
}

double percentile(std::vector<double> v, double p) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<std::size_t>(p * static_cast<double>(v.size())))];
}

}  // namespace

int main(int argc, char** argv) {
  namespace po = boost::program_options;
  po::options_description desc("loc_eval --truth T.csv --estimates E.csv [options]");
  desc.add_options()("help,h", "this help")
      ("truth", po::value<std::string>()->required(), "the simulator's ground truth (CSV)")
      ("estimates", po::value<std::string>()->required(), "the logged estimates (localisation.logfile)")
      ("robot", po::value<int>()->default_value(0), "which robot of the truth file")
      ("png", po::value<std::string>()->default_value(""), "also draw the paths into this PNG")
      ("putdown", po::value<double>()->default_value(-1), "time (s) the robot was put down after a kidnap")
      ("offset", po::value<double>(), "DCM clock offset (s); default the truth file's dcm_offset_us");
  po::variables_map vm;
  if (const auto exit = options::parseToolCommandLine("loc_eval", argc, argv, desc, vm)) return *exit;
  const std::string truthPath = vm["truth"].as<std::string>(), estPath = vm["estimates"].as<std::string>();
  const std::string png = vm["png"].as<std::string>();
  const int robot = vm["robot"].as<int>();
  const double putdownS = vm["putdown"].as<double>();
  std::optional<double> offsetS;  // assigned, not built with ?: (GCC's maybe-uninitialized under -Werror)
  if (vm.count("offset")) offsetS = vm["offset"].as<double>();
  try {
    const std::vector<sim::GroundTruthFrame> truth = sim::readGroundTruth(truthPath);
    std::vector<Estimate> est = readEstimates(estPath);
    const std::optional<std::int64_t> fileOffsetUs = sim::readDcmOffsetUs(truthPath);
    const std::int64_t offsetUs = offsetS ? static_cast<std::int64_t>(std::llround(*offsetS * 1e6))
                                          : fileOffsetUs.value_or(1'000'000);
    std::printf("DCM clock offset: %.3f s (%s)\n", offsetUs / 1e6,
                offsetS ? "--offset" : fileOffsetUs ? "the truth file's dcm_offset_us" : "default, no dcm_offset_us line");
    for (Estimate& e : est) e.timeUs -= offsetUs, e.ballSeenUs -= offsetUs;
    if (truth.empty() || est.empty()) throw std::runtime_error("loc_eval: no rows");
    const std::string name = "robot" + std::to_string(robot);
    auto truthAt = [&](std::int64_t t) -> const sim::GroundTruthFrame& {
      auto it = std::lower_bound(truth.begin(), truth.end(), t,
                                 [](const sim::GroundTruthFrame& f, std::int64_t v) { return f.timeUs < v; });
      if (it == truth.end()) --it;
      return *it;
    };
    std::vector<double> err, herr;
    std::vector<std::pair<cv::Point2d, cv::Point2d>> path;  // truth, estimate
    double convergeS = -1, recoverS = -1;
    const double t0 = static_cast<double>(est.front().timeUs) * 1e-6;
    std::map<int, std::vector<double>> ballErr;  // by true distance, whole metres
    for (const Estimate& e : est) {
      const sim::GroundTruthFrame& f = truthAt(e.timeUs);
      const sim::ObjectTruth& r = f.at(name);
      const double pe = std::hypot(e.x - r.x, e.y - r.y);
      const double he = std::abs(units::normaliseAngle(static_cast<float>(e.theta - r.heading)));
      const double t = static_cast<double>(e.timeUs) * 1e-6;
      const bool good = e.mode == 0 && pe < 300 && he < units::deg2rad(10);
      path.push_back({{r.x, r.y}, {e.x, e.y}});
      if (convergeS < 0 && good) convergeS = t - t0;
      if (putdownS >= 0 && recoverS < 0 && t >= putdownS && good) recoverS = t - putdownS;
      const bool kidnapWindow = putdownS >= 0 && t >= putdownS - 10 && recoverS < 0;
      if (convergeS >= 0 && !kidnapWindow) err.push_back(pe), herr.push_back(he);
      // The ego ball while it is being seen (within 1 s).
      if (e.ballValid && e.timeUs - e.ballSeenUs < 1'000'000 && f.find("ball")) {
        const sim::ObjectTruth& b = *f.find("ball");
        const double d = std::hypot(b.x - r.x, b.y - r.y);
        ballErr[static_cast<int>(d / 1000)].push_back(std::hypot(e.bx - b.x, e.by - b.y));
      }
    }
    std::printf("loc_eval: %zu estimates over %.1f s of %s\n", est.size(),
                static_cast<double>(est.back().timeUs - est.front().timeUs) * 1e-6, name.c_str());
    if (convergeS < 0) {
      std::printf("  never converged (within 300 mm and 10 deg, Kalman filter in charge)\n");
    } else {
      double s = 0, hs = 0;
      for (std::size_t i = 0; i < err.size(); ++i) s += err[i] * err[i], hs += herr[i] * herr[i];
      const double n = static_cast<double>(std::max<std::size_t>(1, err.size()));
      std::printf("  converged after %.2f s\n", convergeS);
      std::printf("  after convergence (%zu estimates): position RMSE %.1f mm, p95 %.1f mm, max %.1f mm; heading RMSE %.2f deg\n",
                  err.size(), std::sqrt(s / n), percentile(err, 0.95), err.empty() ? 0.0 : *std::max_element(err.begin(), err.end()),
                  units::rad2deg(static_cast<float>(std::sqrt(hs / n))));
      std::printf("  above 500 mm after convergence: %.1f %% of estimates\n",
                  100.0 * static_cast<double>(std::count_if(err.begin(), err.end(), [](double v) { return v > 500; })) / n);
    }
    if (putdownS >= 0) {
      if (recoverS < 0) std::printf("  kidnap: not recovered after the put-down at %.1f s\n", putdownS);
      else std::printf("  kidnap: back within 300 mm and 10 deg %.2f s after the put-down\n", recoverS);
    }
    for (const auto& [m, v] : ballErr) {
      double s = 0;
      for (double x : v) s += x * x;
      std::printf("  ego ball, true distance %d-%d m: RMSE %.1f mm over %zu estimates\n", m, m + 1,
                  std::sqrt(s / static_cast<double>(v.size())), v.size());
    }
    if (!png.empty()) {
      const double scale = 0.1;  // px per mm
      const int W = static_cast<int>((field::FULL_LENGTH + 400) * scale), H = static_cast<int>((field::WIDTH + 1750) * scale);
      cv::Mat im(H, W, CV_8UC3, cv::Scalar(40, 110, 40));
      auto px = [&](double x, double y) { return cv::Point(static_cast<int>(W / 2 + x * scale), static_cast<int>(H / 2 - y * scale)); };
      for (const field::LineSegment& l : field::lineSegments())
        cv::line(im, px(l.x1, l.y1), px(l.x2, l.y2), cv::Scalar(255, 255, 255), 2);
      cv::circle(im, px(0, 0), static_cast<int>(field::CENTER_CIRCLE_RADIUS * scale), cv::Scalar(255, 255, 255), 2);
      for (const field::Point& p : field::goalPosts()) cv::circle(im, px(p.x, p.y), 5, p.x > 0 ? cv::Scalar(0, 220, 255) : cv::Scalar(255, 160, 60), -1);
      for (std::size_t i = 1; i < path.size(); ++i) {
        cv::line(im, px(path[i - 1].first.x, path[i - 1].first.y), px(path[i].first.x, path[i].first.y), cv::Scalar(0, 255, 0), 2);
        cv::line(im, px(path[i - 1].second.x, path[i - 1].second.y), px(path[i].second.x, path[i].second.y), cv::Scalar(0, 0, 255), 1);
      }
      cv::putText(im, "truth (green), estimate (red)", {10, 20}, cv::FONT_HERSHEY_SIMPLEX, 0.5, cv::Scalar(255, 255, 255), 1);
      if (!cv::imwrite(png, im)) throw std::runtime_error("loc_eval: cannot write '" + png + "'");
      std::printf("  picture: %s\n", png.c_str());
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 1;
  }
  return 0;
}
