#include "FrameSet.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <stdexcept>

#include "perception/kinematics/Kinematics.hpp"
#include "types/body.hpp"
#include "utils/ReadFile.hpp"

namespace vision::tools {

namespace fs = std::filesystem;

YuvImage RecordedFrame::image() const {
  YuvImage im;
  im.data = yuyv.data();
  im.width = width;
  im.height = storedRows * rowStep;
  im.strideBytes = 2 * width;
  im.rowStep = rowStep;
  im.timestampUs = timestampUs;
  im.camera = geometry ? geometry->camera : kinematics::Camera::Bottom;
  return im;
}

namespace {

void readPng(RecordedFrame& f, const FrameSetOptions& opts) {
  rsfile::checkFile(f.path, rsfile::kImageMaxBytes, "frame");
  cv::Mat m = cv::imread(f.path, cv::IMREAD_GRAYSCALE);
  if (m.empty()) throw std::runtime_error(f.path + ": cannot read as a grey PNG");
  if (m.cols % 4 != 0)
    throw std::runtime_error(f.path + ": width " + std::to_string(m.cols) +
                             " is not a whole number of YUYV pixel pairs (4 bytes)");
  f.width = m.cols / 2;
  f.storedRows = m.rows;
  if (opts.cameraHeight % m.rows != 0 || (opts.cameraHeight / m.rows != 1 && opts.cameraHeight / m.rows != 2))
    throw std::runtime_error(f.path + ": " + std::to_string(m.rows) + " rows is neither the camera's " +
                             std::to_string(opts.cameraHeight) + " nor half of it");
  f.rowStep = opts.cameraHeight / m.rows;
  f.yuyv.resize(static_cast<std::size_t>(m.cols) * static_cast<std::size_t>(m.rows));
  for (int r = 0; r < m.rows; ++r)
    std::copy_n(m.ptr<std::uint8_t>(r), m.cols, f.yuyv.data() + static_cast<std::size_t>(r) * static_cast<std::size_t>(m.cols));
}

}  // namespace

std::vector<RecordedFrame> loadFrameSet(const std::string& dir, const FrameSetOptions& opts) {
  std::vector<RecordedFrame> out;
  const fs::path meta = fs::path(dir) / "meta.json";
  if (fs::exists(meta)) {
    std::istringstream in = rsfile::openFile(meta.string(), rsfile::kTextDataMaxBytes, "frame list");
    nlohmann::json j;
    try {
      in >> j;
    } catch (const std::exception& e) {
      throw std::runtime_error(meta.string() + ": " + e.what());
    }
    if (!j.is_array()) throw std::runtime_error(meta.string() + ": expected an array of frames");
    kinematics::Kinematics kin;
    std::size_t i = 0;
    for (const auto& e : j) {
      const std::string where = meta.string() + " entry " + std::to_string(i++);
      try {
        RecordedFrame f;
        const std::string rel = e.at("frame").get<std::string>();
        f.path = (fs::path(dir) / rel).string();
        f.name = fs::path(rel).stem().string();
        f.timestampUs = e.at("image_timestamp_ms").get<std::int64_t>() * 1000;
        readPng(f, opts);
        if (e.contains("camera_rotation") && !e["camera_rotation"].is_null()) {
          kinematics::RigidTransform pose;
          for (int r = 0; r < 3; ++r)
            for (int c = 0; c < 3; ++c)
              pose.R[static_cast<std::size_t>(r)][static_cast<std::size_t>(c)] =
                  e["camera_rotation"].at(static_cast<std::size_t>(r)).at(static_cast<std::size_t>(c)).get<float>();
          const auto& t = e.at("camera_translation_mm");
          pose.t = {t.at(0).get<float>(), t.at(1).get<float>(), t.at(2).get<float>()};
          kinematics::CameraIntrinsics intr;
          intr.width = f.width;
          intr.height = opts.cameraHeight;
          // The B-Human frames are all from the bottom camera; simulated frame sets
          // (vision_sim) name theirs.
          const std::string cam = e.contains("camera") ? e["camera"].get<std::string>() : "bottom";
          if (cam != "top" && cam != "bottom") throw std::runtime_error(where + ": camera \"" + cam + "\" is neither top nor bottom");
          kinematics::CameraGeometry g;
          kinematics::setCameraPose(g, cam == "top" ? kinematics::Camera::Top : kinematics::Camera::Bottom, intr, pose);
          f.geometry = g;
        }
        if (e.contains("joints_rad") && e["joints_rad"].is_object()) {
          std::array<float, 21> q{};
          for (std::size_t k = 0; k < body::Joints::NUM; ++k)
            q[k] = e["joints_rad"].at(std::string(body::Joints::names[k])).get<float>();
          f.joints = q;
          // §4.6: body rows from our own kinematics (B-Human's log has no body outline).
          if (opts.bodyFromJoints && f.geometry) {
            kinematics::RobotGeometry rg;
            kin.update(q, kinematics::SupportFoot::Left, rg);
            f.geometry->bodyRow = rg.cameraOf(f.geometry->camera).bodyRow;
          }
        }
        out.push_back(std::move(f));
      } catch (const nlohmann::json::exception& ex) {
        throw std::runtime_error(where + ": " + ex.what());
      }
    }
    return out;
  }
  std::vector<fs::path> pngs;
  if (!fs::is_directory(dir)) throw std::runtime_error(dir + ": not a directory");
  for (const auto& p : fs::directory_iterator(dir))
    if (p.path().extension() == ".png") pngs.push_back(p.path());
  std::sort(pngs.begin(), pngs.end());
  for (const auto& p : pngs) {
    RecordedFrame f;
    f.path = p.string();
    f.name = p.stem().string();
    readPng(f, opts);
    out.push_back(std::move(f));
  }
  if (out.empty()) throw std::runtime_error(dir + ": no frames (*.png or meta.json)");
  return out;
}

std::vector<std::uint8_t> doubleRows(const RecordedFrame& f) {
  const std::size_t rowBytes = 2 * static_cast<std::size_t>(f.width);
  std::vector<std::uint8_t> out(rowBytes * static_cast<std::size_t>(f.storedRows) * 2);
  for (int r = 0; r < f.storedRows; ++r)
    for (int k = 0; k < 2; ++k)
      std::copy_n(f.yuyv.data() + rowBytes * static_cast<std::size_t>(r), rowBytes,
                  out.data() + rowBytes * static_cast<std::size_t>(2 * r + k));
  return out;
}

}  // namespace vision::tools
