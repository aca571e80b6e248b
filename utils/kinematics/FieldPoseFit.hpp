// For the overlays on real frames: the B-Human log has no robot field pose, so we find the pose
// that puts the frame's white line pixels on the field lines of types/FieldGeometry.hpp, the way
// the 2010 field-line update matched points against a 1 cm distance map (§5.3.1.3). Only x, y
// and heading are fitted; the camera's height and tilt come from our kinematics alone, so a wrong
// chain (or focal length) shows as lines that cannot all be matched at once.
#pragma once

#include <vector>

#include "YuyvFrame.hpp"
#include "perception/kinematics/CameraGeometry.hpp"

namespace bhuman {

// Distance (mm) from a field point to the nearest line centre (straight lines, penalty crosses
// and the centre circle), precomputed on a grid over the carpet plus a margin.
class FieldLineMap {
 public:
  explicit FieldLineMap(float cellMm = 10);
  float distance(float x, float y) const;  // beyond the grid: the distance to the grid's edge
  static float exactDistance(float x, float y);

 private:
  float cell_, x0_, y0_;
  int nx_, ny_;
  std::vector<float> d_;
};

struct LinePoint {
  float u = 0, v = 0;        // camera pixel (full 640x480 rows)
  kinematics::Point3 robot;  // on the ground, robot-relative
  float rangeMm = 0;
};

// Centres of white runs with green on both ends, scanning columns and rows of the data image,
// below the horizon and above the body exclusion, projected to the ground (up to maxRangeMm).
std::vector<LinePoint> extractLinePoints(const YuyvFrame& frame, const kinematics::CameraGeometry& cam,
                                         float maxRangeMm = 5000);

struct PoseFit {
  AbsCoord pose;              // field pose of the robot-relative origin
  double meanResidualMm = 0;  // of the points within 150 mm of a line
  double inlierFraction = 0;
  // The fit's objective as an RMS: residuals capped at 150 mm, scaled by 1 m / range beyond
  // 1 m (a far point's ground error per pixel is larger). Comparable between camera models.
  double robustRmsMm = 0;
  double unsupported = 0;  // LineSupport::unsupportedFraction at the pose (when checked)
  int points = 0;
};

// Negative evidence: of the field lines a pose predicts inside the image (below the horizon,
// above the body), the fraction with no white pixel within 2 rows or columns. Breaks ties the
// line points alone cannot (inside the centre circle every rotation fits the arc).
class LineSupport {
 public:
  LineSupport(const YuyvFrame& frame, const kinematics::CameraGeometry& cam);
  double unsupportedFraction(const AbsCoord& pose) const;

 private:
  const YuyvFrame& frame_;
  const kinematics::CameraGeometry& cam_;
  std::vector<kinematics::Point3> samples_;  // field points along every line, 25 mm apart
};

// Global search over the field (the field is symmetric under a half turn, so headings are
// searched in [-90, 90) degrees), a local refinement of the best candidates, and, with
// `support`, the choice among them that also explains where no lines are seen.
PoseFit fitPose(const std::vector<LinePoint>& points, const FieldLineMap& map,
                const LineSupport* support = nullptr);
// The residuals at exactly this pose (no fitting).
PoseFit evaluatePose(const std::vector<LinePoint>& points, const FieldLineMap& map, const AbsCoord& pose);
// Only the local refinement, from a known pose (e.g. the same frame under another camera model).
PoseFit refinePose(const std::vector<LinePoint>& points, const FieldLineMap& map, const AbsCoord& start);

}  // namespace bhuman
