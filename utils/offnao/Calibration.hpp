// The Calibration tab (§4.8, §3.2.2): colour training on recorded frames with vision_train's
// trainer (vision::ColourKernel: samples in, the constant-time table out), and the YUV point
// cloud of the classes (Figure 3.4) as a 2-D projection. And re-running runswift's vision on a
// recorded frame (§3.2.2: "run the runswift vision module on a sequence of recorded frames").
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "perception/vision/ColourKernel.hpp"
#include "perception/vision/ColourTable.hpp"
#include "perception/vision/Vision.hpp"
#include "recording/RecordCodec.hpp"

namespace offnao::tool {

class ColourTraining {
 public:
  explicit ColourTraining(float radiusCells = 2.5f, float falloff = 0.5f) : kernel_(radiusCells, falloff) {}
  // Every pixel of the frame inside the rectangle (inclusive camera pixels, clipped) is one
  // sample of `c`, as vision_train does for a "rect" sample. Returns the number of samples.
  long addRect(const recording::CameraRecord& f, int u0, int v0, int u1, int v1, vision::Colour c);
  long samples() const { return kernel_.samples(); }
  vision::ColourTable compile(float minWeight = 0.5f) const { return kernel_.compile(minWeight); }
  // Writes the table (ColourTable's .ctable format, which runswift's vision.colour_table loads).
  void saveTable(const std::string& path, float minWeight = 0.5f) const { compile(minWeight).save(path); }
  const vision::ColourKernel& kernel() const { return kernel_; }

 private:
  vision::ColourKernel kernel_;
};

// One point of the cloud: a classified cell of the table projected to 2-D.
struct CloudPoint {
  float x = 0, y = 0;  // 0..1
  vision::Colour colour = vision::Unclassified;
};
// The table's classified cells (every `stride`-th cell of each axis), seen along a view turned
// by yawRad about the Y axis and tilted by pitchRad: x across, y up, both scaled to 0..1.
std::vector<CloudPoint> colourCloud(const vision::ColourTable& t, float yawRad, float pitchRad, int stride = 2);

// Runs runswift's own vision (robot/perception/vision) on recorded frames.
class VisionRerun {
 public:
  explicit VisionRerun(std::shared_ptr<const vision::ColourTable> table);
  // Throws std::invalid_argument for a frame vision refuses (its size).
  vision::VisionFrame run(const recording::CameraRecord& f, const recording::KinematicsRecord& k);
  const vision::Vision& vision() const { return vision_; }

 private:
  vision::Vision vision_;
};

}  // namespace offnao::tool
