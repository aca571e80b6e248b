// kinematics_overlay: draws the 2010 field lines, goal posts, horizon (§4.5) and body
// exclusion (§4.6), projected through our kinematic chain and camera model, onto real B-Human
// frames, as PNGs to look at. The robot's field pose is not in the log, so it is fitted to the
// frame's line pixels (FieldPoseFit.hpp); height, tilt and focal length are ours alone.
//
//   kinematics_overlay [--data DIR] [--out DIR] [--hfov DEG] [--points] [--start X,Y,DEG | --pose X,Y,DEG] FRAME...
//     --start refines the fit from a known pose; --pose draws at that pose without fitting (as
//     in the §4.7 calibration, where the robot stands on the penalty spot facing the goal).
//   kinematics_overlay --compare-fov DEG,DEG,... FRAME...   (line fit residual per field of view)
//   kinematics_overlay --fit-pitch FRAME...   (the camera pitch the field lines want, against ours
//                                              and B-Human's estimate)
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <optional>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "FrameAnalysis.hpp"
#include "types/FieldGeometry.hpp"

using namespace kinematics;

namespace {

constexpr float DEG = 3.14159265f / 180;

struct Args {
  std::string data, out = ".";
  float hfovDeg = CameraIntrinsics{}.horizontalFovRad / DEG;
  bool points = false, fitPitch = false;
  std::vector<float> compareFov;
  std::vector<int> frames;
  std::optional<AbsCoord> start, pose;
};

[[noreturn]] void usage(const std::string& why) {
  std::fprintf(stderr,
               "kinematics_overlay: %s\n"
               "usage: kinematics_overlay [--data DIR] [--out DIR] [--hfov DEG] [--points]\n"
               "                          [--start X,Y,DEG | --pose X,Y,DEG] FRAME...\n"
               "       kinematics_overlay [--data DIR] --compare-fov DEG,DEG,... FRAME...\n"
               "       kinematics_overlay [--data DIR] [--hfov DEG] --fit-pitch FRAME...\n",
               why.c_str());
  std::exit(2);
}

float number(const std::string& s, const char* what) {
  char* end = nullptr;
  const float v = std::strtof(s.c_str(), &end);
  if (s.empty() || *end || !std::isfinite(v)) usage(std::string(what) + ": '" + s + "' is not a number");
  return v;
}

Args parse(int argc, char** argv) {
  Args a;
  for (int i = 1; i < argc; ++i) {
    const std::string s = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) usage(s + " needs a value");
      return argv[++i];
    };
    if (s == "--data") a.data = value();
    else if (s == "--out") a.out = value();
    else if (s == "--hfov") a.hfovDeg = number(value(), "--hfov");
    else if (s == "--points") a.points = true;
    else if (s == "--fit-pitch") a.fitPitch = true;
    else if (s == "--start" || s == "--pose") {
      std::stringstream in(value());
      std::vector<float> v;
      for (std::string item; std::getline(in, item, ',');) v.push_back(number(item, s.c_str()));
      if (v.size() != 3) usage(s + " wants X,Y,DEG (mm, mm, degrees)");
      (s == "--start" ? a.start : a.pose) = AbsCoord{v[0], v[1], v[2] * DEG, {}};
    }
    else if (s == "--compare-fov") {
      std::stringstream in(value());
      for (std::string item; std::getline(in, item, ',');) a.compareFov.push_back(number(item, "--compare-fov"));
    } else if (s == "-h" || s == "--help") usage("help");
    else if (!s.empty() && s[0] == '-') usage("unknown option " + s);
    else {
      const float f = number(s, "frame");
      if (f < 0 || f != std::floor(f)) usage("frame '" + s + "' is not an index");
      a.frames.push_back(static_cast<int>(f));
    }
  }
  if (a.frames.empty()) usage("no frames given");
  if (a.data.empty()) a.data = bhuman::defaultDir();
  return a;
}

void drawPolyline(cv::Mat& img, const CameraGeometry& cam, const AbsCoord& pose,
                  const std::vector<Point3>& fieldPts, const cv::Scalar& colour, int thickness) {
  std::optional<Pixel> last;
  for (const Point3& fp : fieldPts) {
    const auto p = cam.robotToPixel(fieldToRobot(pose, fp));
    if (p && last && std::abs(p->u - last->u) < 4000 && std::abs(p->v - last->v) < 4000)
      cv::line(img, cv::Point2f(last->u, last->v), cv::Point2f(p->u, p->v), colour, thickness, cv::LINE_AA);
    last = p;
  }
}

void drawOverlay(cv::Mat& img, const bhuman::FrameResult& r, bool points) {
  const CameraGeometry& cam = r.geometry.cameraOf(Camera::Bottom);
  const AbsCoord& pose = r.fit.pose;
  const cv::Scalar red(0, 0, 255), yellow(0, 255, 255), magenta(255, 0, 255), cyan(255, 255, 0);
  for (const auto& s : field::lineSegments()) {
    std::vector<Point3> pts;
    const float len = std::hypot(s.x2 - s.x1, s.y2 - s.y1);
    const int n = std::max(2, static_cast<int>(len / 20));
    for (int i = 0; i <= n; ++i) {
      const float t = static_cast<float>(i) / static_cast<float>(n);
      pts.push_back({s.x1 + t * (s.x2 - s.x1), s.y1 + t * (s.y2 - s.y1), 0});
    }
    drawPolyline(img, cam, pose, pts, red, 2);
  }
  std::vector<Point3> circle;
  for (int i = 0; i <= 360; ++i)
    circle.push_back({field::CENTER_CIRCLE_RADIUS * std::cos(i * DEG), field::CENTER_CIRCLE_RADIUS * std::sin(i * DEG), 0});
  drawPolyline(img, cam, pose, circle, red, 2);
  for (const auto& post : field::goalPosts())
    drawPolyline(img, cam, pose, {{post.x, post.y, 0}, {post.x, post.y, field::GOAL_POST_HEIGHT}}, cyan, 2);
  // §4.5 the horizon.
  if (cam.horizon.exists)
    cv::line(img, cv::Point2f(0, cam.horizon.leftRow), cv::Point2f(639, cam.horizon.rightRow), yellow, 2, cv::LINE_AA);
  // §4.6 body exclusion: the first body row per column.
  for (int u = 1; u < cam.intrinsics.width; ++u)
    if (cam.bodyRow[u] < cam.intrinsics.height || cam.bodyRow[u - 1] < cam.intrinsics.height)
      cv::line(img, cv::Point(u - 1, cam.bodyRow[u - 1]), cv::Point(u, cam.bodyRow[u]), magenta, 2);
  if (points)
    for (const auto& p : r.points) cv::circle(img, cv::Point2f(p.u, p.v), 1, cv::Scalar(255, 128, 0), -1);
  char text[160];
  std::snprintf(text, sizeof text, "fitted pose (%.0f, %.0f, %.1f deg)  line residual %.1f mm  inliers %.0f%%  unseen %.0f%%",
                pose.x, pose.y, pose.theta / DEG, r.fit.meanResidualMm, 100 * r.fit.inlierFraction,
                100 * r.fit.unsupported);
  cv::putText(img, text, cv::Point(8, 20), cv::FONT_HERSHEY_SIMPLEX, 0.5, cv::Scalar(0, 0, 0), 3);
  cv::putText(img, text, cv::Point(8, 20), cv::FONT_HERSHEY_SIMPLEX, 0.5, cv::Scalar(255, 255, 255), 1);
}

}  // namespace

int main(int argc, char** argv) {
  try {
    const Args a = parse(argc, argv);
    const auto frames = bhuman::loadFrames(a.data);
    const bhuman::FieldLineMap map;
    auto frameAt = [&](int i) -> const bhuman::Frame& {
      if (i >= static_cast<int>(frames.size()))
        throw std::runtime_error("frame " + std::to_string(i) + ": the data has " + std::to_string(frames.size()));
      if (!frames[i].joints) throw std::runtime_error("frame " + std::to_string(i) + " has no joint angles");
      return frames[i];
    };
    if (!a.compareFov.empty()) {
      std::printf("horizontal FOV (deg):");
      for (float fov : a.compareFov) std::printf(" %8.2f", fov);
      std::printf("   (robust RMS line residual, mm; lower fits better)\n");
      std::vector<double> total(a.compareFov.size(), 0);
      for (int i : a.frames) {
        const auto image = bhuman::YuyvFrame::load(frameAt(i).png);
        std::printf("frame %3d:           ", i);
        // One global search per model, then each refined from the best pose found by any
        // model, so that every model is judged at its own best pose near the same place.
        std::vector<bhuman::FrameResult> rs;
        for (float fov : a.compareFov) rs.push_back(bhuman::analyse(frameAt(i), image, fov, map));
        std::size_t bestK = 0;
        for (std::size_t k = 1; k < rs.size(); ++k)
          if (rs[k].fit.robustRmsMm < rs[bestK].fit.robustRmsMm) bestK = k;
        for (std::size_t k = 0; k < a.compareFov.size(); ++k) {
          const bhuman::FrameResult refined = bhuman::analyse(frameAt(i), image, a.compareFov[k], map, 0, &rs[bestK].fit.pose);
          const double rms = std::min(rs[k].fit.robustRmsMm, refined.fit.robustRmsMm);
          std::printf(" %8.1f", rms);
          total[k] += rms;
        }
        std::printf("\n");
      }
      std::printf("mean:                ");
      for (double t : total) std::printf(" %8.1f", t / static_cast<double>(a.frames.size()));
      std::printf("\n");
      return 0;
    }
    if (a.fitPitch) {
      std::printf("frame  line-fitted pitch  ours   B-Human  (deg; fitted - ours, fitted - B-Human)  rms(mm)\n");
      for (int i : a.frames) {
        const auto& f = frameAt(i);
        const bhuman::PitchFit p = bhuman::fitPitch(f, bhuman::YuyvFrame::load(f.png), a.hfovDeg, map);
        std::printf("%5d  %8.2f          %6.2f  %6.2f   (%+5.2f, %+5.2f)  %.1f -> %.1f\n", i, p.linesDeg, p.oursDeg,
                    p.theirsDeg, p.linesDeg - p.oursDeg, p.linesDeg - p.theirsDeg, p.rmsOursMm, p.rmsFittedMm);
      }
      return 0;
    }
    for (int i : a.frames) {
      const auto& f = frameAt(i);
      const auto image = bhuman::YuyvFrame::load(f.png);
      bhuman::FrameResult r = bhuman::analyse(f, image, a.hfovDeg, map, 0, a.start ? &*a.start : nullptr);
      if (a.pose) r.fit = bhuman::evaluatePose(r.points, map, *a.pose);
      cv::Mat img = image.toBgrFullHeight();
      drawOverlay(img, r, a.points);
      char name[64];
      std::snprintf(name, sizeof name, "/overlay_%03d.png", i);
      const std::string path = a.out + name;
      if (!cv::imwrite(path, img)) throw std::runtime_error("cannot write " + path);
      std::printf("frame %3d: %zu line points, pose (%.0f, %.0f, %.1f deg), residual %.1f mm, %.0f%% inliers, "
                  "camera %.1f mm up, pitch %.2f deg -> %s\n",
                  i, r.points.size(), r.fit.pose.x, r.fit.pose.y, r.fit.pose.theta / DEG, r.fit.meanResidualMm,
                  100 * r.fit.inlierFraction, r.comparison.oursHeightMm, r.comparison.oursPitchRad / DEG, path.c_str());
    }
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "kinematics_overlay: %s\n", e.what());
    return 1;
  }
}
