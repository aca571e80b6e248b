#include "perception/vision/Vision.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "perception/vision/FieldLineDetector.hpp"
#include "perception/vision/GoalDetector.hpp"
#include "utils/time.hpp"

namespace vision {

namespace {

// §4.10 for localisation: the edge line on the ground, as its foot of the perpendicular
// from the robot (distance, heading).
void edgeToGround(const EdgeLineSal& l, const kinematics::CameraGeometry& g, int width, FieldEdgeLine& e) {
  const float D = SALIENCY_DENSITY;
  e.t1 = l.t1, e.t2 = l.t2, e.t3 = l.t3 * D, e.inliers = l.inliers;
  e.groundValid = false;
  const float u0 = 0, u1 = static_cast<float>(width - 1);
  const float v0 = -(e.t1 * u0 + e.t3) / e.t2, v1 = -(e.t1 * u1 + e.t3) / e.t2;
  const auto a = g.pixelToPlane(u0, v0), b = g.pixelToPlane(u1, v1);
  if (!a || !b) return;
  const float dx = b->x - a->x, dy = b->y - a->y, len = std::hypot(dx, dy);
  if (len < 1) return;
  // Foot of the perpendicular from the origin.
  const float t = -(a->x * dx + a->y * dy) / (len * len);
  const float fx = a->x + t * dx, fy = a->y + t * dy;
  e.rr.distance = std::hypot(fx, fy);
  e.rr.heading = std::atan2(fy, fx);
  const float sd = 0.1f * e.rr.distance + 50.0f;
  e.rr.var = {sd * sd, 0, 0, 0.05f * 0.05f};
  e.groundValid = true;
}

}  // namespace

Vision::Vision(std::shared_ptr<const ColourTable> table, const VisionParams& params)
    : table_(std::move(table)), params_(params), saliency_(std::make_unique<Saliency>()),
      regions_(std::make_unique<RegionResult>()) {
  if (!table_) throw std::invalid_argument("Vision: no colour table");
}

void Vision::process(const YuvImage& im, const kinematics::CameraGeometry& g, VisionFrame& out,
                     StageTimes* times) {
  if (!im.valid() || im.width % SALIENCY_DENSITY || im.height % SALIENCY_DENSITY ||
      im.width > SALIENCY_DENSITY * MAX_SAL_COLS || im.height > SALIENCY_DENSITY * MAX_SAL_ROWS)
    throw std::invalid_argument("vision: malformed frame " + std::to_string(im.width) + "x" +
                                std::to_string(im.height) + " (row step " + std::to_string(im.rowStep) +
                                ", stride " + std::to_string(im.strideBytes) + ")");
  if (g.intrinsics.width != im.width || g.intrinsics.height != im.height)
    throw std::invalid_argument("vision: frame " + std::to_string(im.width) + "x" + std::to_string(im.height) +
                                " but camera geometry " + std::to_string(g.intrinsics.width) + "x" +
                                std::to_string(g.intrinsics.height));
  std::int64_t t0 = times ? static_cast<std::int64_t>(rstime::nowNs()) : 0;
  auto lap = [&](Stage s) {
    if (!times) return;
    const auto t = static_cast<std::int64_t>(rstime::nowNs());
    times->ns[s] = t - t0;
    t0 = t;
  };
  out.camera = im.camera;
  out.timestampUs = im.timestampUs;
  const int cols = im.width / SALIENCY_DENSITY, rows = im.height / SALIENCY_DENSITY;
  prefetchSaliencyStart(im);  // the frame is not in the cache; the geometry needs no pixels
  computeSaliencyGeometry(g, cols, rows, geo_);
  buildSaliency(im, *table_, geo_, *saliency_);
  lap(SaliencyStage);
  detectFieldEdge(*saliency_, geo_, params_, edge_);
  lap(FieldEdgeStage);
  builder_.build(*saliency_, edge_, params_, *regions_);
  lap(RegionStage);
  detectRobotsStage1(*saliency_, edge_, *regions_, params_, robots_);
  lap(RobotStage);
  const FullRes img{im, *table_};
  ball_.detect(img, *saliency_, geo_, edge_, *regions_, robots_, g, params_, out);
  lap(BallStage);
  detectGoals(img, *saliency_, edge_, robots_, g, params_, out);
  lap(GoalStage);
  detectFieldLines(*regions_, g, out);
  lap(LineStage);
  detectRobotsStage2(*saliency_, edge_, out, g, params_, out);
  out.numEdges = edge_.numLines;
  for (int i = 0; i < edge_.numLines; ++i)
    edgeToGround(edge_.lines[static_cast<std::size_t>(i)], g, im.width, out.edges[static_cast<std::size_t>(i)]);
  lap(OutputStage);
}

}  // namespace vision
