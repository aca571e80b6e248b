#include "perception/vision/FieldLineDetector.hpp"

#include <cmath>

namespace vision {

void detectFieldLines(const RegionResult& rr, const kinematics::CameraGeometry& g, VisionFrame& out) {
  out.numLinePoints = 0;
  int total = 0;
  for (int i = 0; i < rr.numRegions; ++i) {
    const Region& r = rr.regions[static_cast<std::size_t>(i)];
    if (!r.deleted && r.type == RegionType::FieldLine) total += r.numRuns;
  }
  if (total == 0) return;
  // Two points a run; skip runs so the 40 points cover every line region evenly.
  const int skip = (2 * total + VisionFrame::MAX_FIELD_LINE_POINTS - 1) / VisionFrame::MAX_FIELD_LINE_POINTS;
  int k = 0;
  auto add = [&](int x, int y) {
    if (out.numLinePoints >= VisionFrame::MAX_FIELD_LINE_POINTS) return;
    const float u = static_cast<float>(x * SALIENCY_DENSITY), v = static_cast<float>(y * SALIENCY_DENSITY);
    const auto p = g.pixelToRR(u, v);
    if (!p) return;
    FieldLinePoint& pt = out.linePoints[static_cast<std::size_t>(out.numLinePoints++)];
    pt.u = u, pt.v = v, pt.rr = *p;
    // Saliency accuracy: 4 px in the image, so the distance error grows with the distance.
    const float sd = 0.04f * p->distance + 0.02f * p->distance * p->distance / 1000.0f + 20.0f;
    pt.rr.var = {sd * sd, 0, 0, (4.0f / g.focalPx) * (4.0f / g.focalPx)};
  };
  for (int i = 0; i < rr.numRegions; ++i) {
    const Region& r = rr.regions[static_cast<std::size_t>(i)];
    if (r.deleted || r.type != RegionType::FieldLine) continue;
    for (int ri = r.firstRun; ri >= 0; ri = rr.runs[static_cast<std::size_t>(ri)].next) {
      const Run& run = rr.runs[static_cast<std::size_t>(ri)];
      if (k++ % skip) continue;
      if (!run.fieldEdge) add(run.x, run.startY);  // a run from the field edge starts on no line
      add(run.x, run.endY + 1);
    }
  }
}

}  // namespace vision
