// The vision pipeline (§4.1 order): saliency scan with histograms (§4.9) -> field edge
// (§4.10) -> region builder (§4.11) -> robots stage 1 (§4.13.1) -> ball (§4.14), goal posts
// (§4.15), field lines (§4.12) -> robots stage 2 (§4.13.2) -> robot-relative field edges.
// One Vision per camera; process() runs a frame in place: no allocation, no OpenCV, no Eigen.
// The intermediate results stay readable for the tools (overlays, evaluation).
#pragma once

#include <array>
#include <cstdint>
#include <memory>

#include "perception/kinematics/CameraGeometry.hpp"
#include "perception/vision/BallDetector.hpp"
#include "perception/vision/ColourTable.hpp"
#include "perception/vision/FieldEdge.hpp"
#include "perception/vision/RegionBuilder.hpp"
#include "perception/vision/RobotDetector.hpp"
#include "perception/vision/Saliency.hpp"
#include "perception/vision/VisionParams.hpp"
#include "perception/vision/VisionTypes.hpp"
#include "perception/vision/YuvImage.hpp"

namespace vision {

enum Stage { SaliencyStage, FieldEdgeStage, RegionStage, RobotStage, BallStage, GoalStage,
             LineStage, OutputStage, NUM_STAGES };
inline constexpr std::array<const char*, NUM_STAGES> stageNames = {
    "saliency", "field_edge", "regions", "robots1", "ball", "goals", "lines", "robots2+edges"};

struct StageTimes {
  std::array<std::int64_t, NUM_STAGES> ns{};
};

class Vision {
 public:
  Vision(std::shared_ptr<const ColourTable> table, const VisionParams& params = {});

  // Throws std::invalid_argument if the image is malformed or its size is not the geometry's
  // (both are camera pixels: a half-height frame has rowStep 2 and the camera's height).
  void process(const YuvImage& im, const kinematics::CameraGeometry& g, VisionFrame& out,
               StageTimes* times = nullptr);

  const ColourTable& table() const { return *table_; }
  const VisionParams& params() const { return params_; }
  const Saliency& saliency() const { return *saliency_; }
  const SaliencyGeometry& saliencyGeometry() const { return geo_; }
  const FieldEdgeResult& fieldEdge() const { return edge_; }
  const RegionResult& regions() const { return *regions_; }
  const RobotStage1& robots() const { return robots_; }
  const BallDetector& ball() const { return ball_; }

 private:
  std::shared_ptr<const ColourTable> table_;
  VisionParams params_;
  std::unique_ptr<Saliency> saliency_;       // large: on the heap once, never per frame
  std::unique_ptr<RegionResult> regions_;
  SaliencyGeometry geo_;
  FieldEdgeResult edge_;
  RegionBuilder builder_;
  RobotStage1 robots_;
  BallDetector ball_;
};

}  // namespace vision
