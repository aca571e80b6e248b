// §4.14 ball detection: the largest possible-ball region that passes the robot and
// background-noise checks, edge points found in the full-resolution image at the density the
// region's size allows (§4.14.1), a circle from the median of 40 three-point fits with the
// outliers trimmed (§4.14.2), the final sanity checks and the distance (§4.14.3).
#pragma once

#include <array>

#include "perception/kinematics/CameraGeometry.hpp"
#include "perception/vision/FieldEdge.hpp"
#include "perception/vision/FullRes.hpp"
#include "perception/vision/RegionBuilder.hpp"
#include "perception/vision/RobotDetector.hpp"
#include "perception/vision/VisionTypes.hpp"

namespace vision {

struct BallDebug {
  static constexpr int MAX_EDGE_POINTS = 1000;  // [C] MAX_BALL_EDGE_POINTS
  int region = -1;
  int numPoints = 0;
  std::array<std::int16_t, MAX_EDGE_POINTS> u{}, v{};
  const char* rejected = nullptr;  // the failed sanity check, for the tools
};

class BallDetector {
 public:
  // Fills out.ball / out.ballSeen.
  void detect(const FullRes& img, const Saliency& s, const SaliencyGeometry& geo,
              const FieldEdgeResult& edge, const RegionResult& regions, const RobotStage1& robots,
              const kinematics::CameraGeometry& g, const VisionParams& p, VisionFrame& out);
  const BallDebug& debug() const { return dbg_; }

 private:
  bool chooseRegion(const Saliency& s, const SaliencyGeometry& geo, const RegionResult& rr,
                    const RobotStage1& robots, const VisionParams& p);
  void findEdges(const FullRes& img, const RegionResult& rr, const VisionParams& p);
  void addPoint(int u, int v);
  int scanVertical(const FullRes& img, int u, int v0, int dir, const VisionParams& p) const;
  int scanHorizontal(const FullRes& img, int u0, int v, int dir, const VisionParams& p) const;
  bool fitCircle(float& cu, float& cv, float& r);

  BallDebug dbg_;
  std::array<float, 64> cx_{}, cy_{}, cr_{};
};

}  // namespace vision
