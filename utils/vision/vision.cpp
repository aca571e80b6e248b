// vision: runs the pipeline over a directory of recorded frames (FrameSet.hpp) and writes,
// per frame, an overlay PNG (classified saliency image; field edge and regions; ball edge
// points and fitted circle; detections on the frame) and one JSON of all detections.
//   vision --frames DIR --table FILE.ctable --out OUTDIR [--no-overlays] [--only NAME]
#include <boost/program_options.hpp>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <optional>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "DetectionsJson.hpp"
#include "FrameSet.hpp"
#include "Overlay.hpp"
#include "ToolOptions.hpp"
#include "perception/vision/Vision.hpp"
#include "utils/options.hpp"

using namespace vision;

namespace {


cv::Mat overlay(const tools::RecordedFrame& f, const Vision& vis, const VisionFrame& det) {
  const YuvImage im = f.image();
  const int W = im.width, H = im.height, D = SALIENCY_DENSITY;
  const Saliency& s = vis.saliency();
  // Panel 1: the classified saliency image.
  cv::Mat cls(H, W, CV_8UC3);
  for (int x = 0; x < s.cols; ++x)
    for (int y = 0; y < s.rows; ++y)
      cv::rectangle(cls, cv::Rect(x * D, y * D, D, D), tools::displayColour(s.at(x, y)), cv::FILLED);
  // Panel 2: horizon, field-edge candidates and lines, regions by type.
  cv::Mat reg = cls * 0.35;
  const auto& geo = vis.saliencyGeometry();
  const auto& fe = vis.fieldEdge();
  for (int x = 0; x < s.cols; ++x) {
    cv::rectangle(reg, cv::Rect(x * D, geo.horizon[static_cast<std::size_t>(x)] * D, D, 1), {255, 0, 255}, cv::FILLED);
    if (fe.candidate[static_cast<std::size_t>(x)] >= 0)
      cv::circle(reg, {x * D + 2, fe.candidate[static_cast<std::size_t>(x)] * D}, 2, {0, 255, 255}, cv::FILLED);
    cv::rectangle(reg, cv::Rect(x * D, fe.edgeRow[static_cast<std::size_t>(x)] * D, D, 2), {0, 128, 255}, cv::FILLED);
  }
  const RegionResult& rr = vis.regions();
  for (int i = 0; i < rr.numRegions; ++i) {
    const Region& g = rr.regions[static_cast<std::size_t>(i)];
    if (g.deleted) continue;
    const cv::Scalar c = g.type == RegionType::Ball ? cv::Scalar(0, 128, 255)
                         : g.type == RegionType::Robot ? cv::Scalar(255, 0, 255)
                         : g.type == RegionType::FieldLine ? cv::Scalar(255, 255, 255) : cv::Scalar(90, 90, 90);
    for (int ri = g.firstRun; ri >= 0; ri = rr.runs[static_cast<std::size_t>(ri)].next) {
      const Run& run = rr.runs[static_cast<std::size_t>(ri)];
      cv::line(reg, {run.x * D + 2, run.startY * D}, {run.x * D + 2, run.endY * D + D - 1}, c, 2);
    }
    cv::rectangle(reg, cv::Rect(g.minX * D, g.minY * D, g.width() * D, g.height() * D), c, 1);
  }
  for (int k = 0; k < vis.robots().num; ++k) {
    const auto& b = vis.robots().robots[static_cast<std::size_t>(k)];
    cv::rectangle(reg, cv::Rect(b.sal.left * D, b.sal.top * D, (b.sal.right - b.sal.left + 1) * D, (b.sal.bottom - b.sal.top + 1) * D),
                  b.team == Red ? cv::Scalar(160, 0, 255) : cv::Scalar(255, 64, 0), 2);
  }
  // Panel 3: the frame with the ball's edge points and circle.
  cv::Mat rgb = tools::toBgr(im);
  cv::Mat edges = rgb.clone();
  const BallDebug& bd = vis.ball().debug();
  for (int i = 0; i < bd.numPoints; ++i)
    cv::circle(edges, {bd.u[static_cast<std::size_t>(i)], bd.v[static_cast<std::size_t>(i)]}, 1, {255, 0, 255}, cv::FILLED);
  if (det.ballSeen)
    cv::circle(edges, {static_cast<int>(det.ball.centreU + 0.5f), static_cast<int>(det.ball.centreV + 0.5f)},
               static_cast<int>(det.ball.radiusPx + 0.5f), {0, 255, 255}, 1);
  if (bd.rejected) cv::putText(edges, std::string("ball rejected: ") + bd.rejected, {5, H - 10}, cv::FONT_HERSHEY_SIMPLEX, 0.5, {0, 0, 255}, 1);
  // Panel 4: detections.
  cv::Mat out = rgb.clone();
  for (int i = 0; i < det.numEdges; ++i) {
    const auto& e = det.edges[static_cast<std::size_t>(i)];
    const float v0 = -e.t3 / e.t2, v1 = -(e.t1 * static_cast<float>(W - 1) + e.t3) / e.t2;
    cv::line(out, {0, static_cast<int>(v0)}, {W - 1, static_cast<int>(v1)}, {0, 128, 255}, 2);
  }
  for (int i = 0; i < det.numLinePoints; ++i)
    cv::circle(out, {static_cast<int>(det.linePoints[static_cast<std::size_t>(i)].u), static_cast<int>(det.linePoints[static_cast<std::size_t>(i)].v)}, 3, {255, 0, 255}, 1);
  for (int i = 0; i < det.numPosts; ++i) {
    const auto& p = det.posts[static_cast<std::size_t>(i)];
    cv::rectangle(out, cv::Rect(p.box.left, p.box.top, p.box.right - p.box.left + 1, p.box.bottom - p.box.top + 1), {0, 255, 255}, 2);
    char buf[96];
    std::snprintf(buf, sizeof buf, "%s %s %.0fmm", std::string(colourNames[p.colour]).c_str(), tools::sideName(p.side), p.rr.distance);
    cv::putText(out, buf, {p.box.left, std::max(12, p.box.bottom + 14)}, cv::FONT_HERSHEY_SIMPLEX, 0.45, {0, 255, 255}, 1);
  }
  for (int i = 0; i < det.numRobots; ++i) {
    const auto& r = det.robots[static_cast<std::size_t>(i)];
    cv::rectangle(out, cv::Rect(r.box.left, r.box.top, r.box.right - r.box.left + 1, r.box.bottom - r.box.top + 1),
                  r.team == Red ? cv::Scalar(160, 0, 255) : cv::Scalar(255, 64, 0), 2);
  }
  if (det.ballSeen) {
    cv::circle(out, {static_cast<int>(det.ball.centreU + 0.5f), static_cast<int>(det.ball.centreV + 0.5f)},
               static_cast<int>(det.ball.radiusPx + 0.5f), {255, 255, 0}, 2);
    char buf[96];
    std::snprintf(buf, sizeof buf, "ball %.0fmm (radius: %.0fmm)", det.ball.rr.distance, det.ball.radiusDistanceMm);
    cv::putText(out, buf, {5, 15}, cv::FONT_HERSHEY_SIMPLEX, 0.5, {255, 255, 0}, 1);
  }
  cv::Mat top, bottom, all;
  cv::hconcat(cls, reg, top);
  cv::hconcat(edges, out, bottom);
  cv::vconcat(top, bottom, all);
  return all;
}

}  // namespace

int main(int argc, char** argv) {
  namespace po = boost::program_options;
  po::options_description desc("vision --frames DIR --table FILE.ctable --out OUTDIR [options]");
  tools::addFrameOptions(desc);
  tools::addBallRadiusOption(desc);
  desc.add_options()
      ("out", po::value<std::string>()->required(), "folder for the overlays and detections.json")
      ("only", po::value<std::string>(), "only the frame of this name")
      ("no-overlays", "write detections.json only");
  po::variables_map vm;
  if (const auto exit = options::parseToolCommandLine("vision", argc, argv, desc, vm)) return *exit;
  const bool overlays = vm.count("no-overlays") == 0;
  const std::string outDir = vm["out"].as<std::string>();
  std::optional<std::string> only;  // assigned, not built with ?: (GCC's maybe-uninitialized)
  if (vm.count("only")) only = vm["only"].as<std::string>();
  try {
    auto table = std::make_shared<const ColourTable>(ColourTable::load(vm["table"].as<std::string>()));
    const auto frames = tools::loadFrameSet(vm["frames"].as<std::string>());
    std::filesystem::create_directories(outDir);
    Vision vis(table, tools::paramsFrom(vm));
    nlohmann::json all = nlohmann::json::array();
    VisionFrame det;
    for (const auto& f : frames) {
      if (only && f.name != *only) continue;
      kinematics::CameraGeometry g;
      if (f.geometry) {
        g = *f.geometry;
      } else {  // no pose recorded: a level camera at a standing Nao's bottom-camera height
        kinematics::CameraIntrinsics in;
        in.width = f.width;
        in.height = f.storedRows * f.rowStep;
        kinematics::RigidTransform pose;
        pose.t = {50, 0, 460};
        kinematics::setCameraPose(g, kinematics::Camera::Bottom, in, pose);
      }
      vis.process(f.image(), g, det);
      nlohmann::json j = tools::toJson(det);
      j["frame"] = f.name;
      all.push_back(j);
      if (overlays) cv::imwrite(outDir + "/" + f.name + ".png", overlay(f, vis, det));
    }
    std::ofstream(outDir + "/detections.json") << all.dump(1) << "\n";
    std::printf("vision: %zu frames, detections in %s/detections.json\n", all.size(), outDir.c_str());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "vision: %s\n", e.what());
    return 1;
  }
  return 0;
}
