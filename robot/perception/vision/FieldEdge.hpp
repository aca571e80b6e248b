// §4.10 field-edge detection on the saliency image: per column the first green below the
// horizon (the top-most green not above a black pixel, for neighbouring fields), then RANSAC
// for a line t1 x + t2 y + t3 = 0, its consensus removed, RANSAC again for a second line
// among the points on or below the first, kept only if it leaves the first line's consensus
// on or below itself (two edges of one convex field meet at a corner).
// The field edge row of each column (what the region builder scans below) is the lower of
// the lines there: the field is the intersection of the half-planes below them.
#pragma once

#include <array>
#include <cstdint>

#include "perception/vision/Saliency.hpp"
#include "perception/vision/VisionParams.hpp"

namespace vision {

struct EdgeLineSal {
  float t1 = 0, t2 = 0, t3 = 0;  // saliency pixels; (t1, t2) unit, t2 > 0 when not vertical
  int inliers = 0;
  float rowAt(float x) const { return -(t1 * x + t3) / t2; }
};

struct FieldEdgeResult {
  int numCandidates = 0;
  std::array<std::int16_t, MAX_SAL_COLS> candidate{};  // per column, -1: no green
  int numLines = 0;
  std::array<EdgeLineSal, 2> lines;
  bool wholeImageIsField = false;
  // The first saliency row of each column below the field edge (0..rows).
  std::array<std::int16_t, MAX_SAL_COLS> edgeRow{};
};

void detectFieldEdge(const Saliency& s, const SaliencyGeometry& geo, const VisionParams& p,
                     FieldEdgeResult& out);

}  // namespace vision
