// Workstation side of vision: a directory of recorded frames as YuvImages, with each frame's
// camera geometry when the recording has it. Understands the real-frame layout of
// ../shared/data/bhuman2009 (README.md there): frames/NNN.png are 8-bit grey PNGs holding raw
// YUYV bytes (2 bytes a pixel), meta.json gives per frame the camera pose (B-Human's estimate)
// and the joint angles. A directory without meta.json is read as *.png in name order.
// OpenCV (PNG I/O) is used here only, never in the pipeline.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "perception/kinematics/CameraGeometry.hpp"
#include "perception/vision/YuvImage.hpp"

namespace vision::tools {

struct RecordedFrame {
  std::string name;                     // e.g. "000"
  std::string path;
  std::vector<std::uint8_t> yuyv;       // storedRows x (2 * width) bytes
  int width = 0, storedRows = 0, rowStep = 1;
  std::int64_t timestampUs = 0;
  std::optional<kinematics::CameraGeometry> geometry;  // from the recording's camera pose
  std::optional<std::array<float, 21>> joints;         // body::Joints order, rad

  YuvImage image() const;
};

struct FrameSetOptions {
  int cameraHeight = 480;        // rows of the camera the frames came from
  bool bodyFromJoints = true;    // §4.6 body rows from the joint angles through rs_kinematics
};

// Throws std::runtime_error naming the file and the problem.
std::vector<RecordedFrame> loadFrameSet(const std::string& dir, const FrameSetOptions& opts = {});

// A whole 640x480 frame built from a half-height one by doubling its rows (the benchmark's
// input: "rows doubled from the real frames to 640x480").
std::vector<std::uint8_t> doubleRows(const RecordedFrame& f);

}  // namespace vision::tools
