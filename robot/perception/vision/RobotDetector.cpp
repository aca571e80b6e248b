#include "perception/vision/RobotDetector.hpp"

#include <algorithm>
#include <cmath>

namespace vision {

namespace {

bool adjacent(const ImageBox& a, const ImageBox& b) {
  return a.left <= b.right + 1 && b.left <= a.right + 1;
}

void unite(ImageBox& a, const ImageBox& b) {
  a.left = std::min(a.left, b.left), a.right = std::max(a.right, b.right);
  a.top = std::min(a.top, b.top), a.bottom = std::max(a.bottom, b.bottom);
}

void uniteColours(RobotCandidate& a, const RobotCandidate& b) {
  if (b.robotColours.right < b.robotColours.left) return;
  if (a.robotColours.right < a.robotColours.left) a.robotColours = b.robotColours;
  else unite(a.robotColours, b.robotColours);
}

}  // namespace

void detectRobotsStage1(const Saliency& s, const FieldEdgeResult& edge, const RegionResult& rr,
                        const VisionParams& p, RobotStage1& out) {
  out.num = 0;
  const int cols = s.cols, rows = s.rows;
  std::array<RobotCandidate, RobotStage1::MAX> removed{};
  int numRemoved = 0;
  for (int k = 0; k < rr.numRobotRegions; ++k) {
    const RobotRegion& b = rr.robots[static_cast<std::size_t>(k)];
    if (b.deleted) continue;
    RobotCandidate c;
    c.sal = {b.minX, b.minY, b.maxX, b.maxY};
    c.robotColours = {b.robotMinX, b.robotMinY, b.robotMaxX, b.robotMaxY};
    c.numRobotPixels = b.count[Red] + b.count[Blue];
    if (c.numRobotPixels) c.team = b.count[Red] >= b.count[Blue] ? Red : Blue;
    int edgeTop = rows;
    for (int x = b.minX; x <= b.maxX; ++x) edgeTop = std::min<int>(edgeTop, edge.edgeRow[static_cast<std::size_t>(x)]);
    // §4.13.1 sanity checks.
    const bool bad = b.minY > edgeTop + 1 || b.numFieldEdgeRuns * 3 < b.width() ||
                     b.width() < p.minRobotWidth || b.count[White] < p.minWhiteInRobot ||
                     (b.minY <= 0 && b.maxY >= rows - 1 && b.width() * 3 < cols && b.minX > 0 &&
                      b.maxX < cols - 1);
    if (bad) {
      if (numRemoved < RobotStage1::MAX) removed[static_cast<std::size_t>(numRemoved++)] = c;
      continue;
    }
    // Too few band pixels in the region: search the rows above it (the band is often above
    // the field edge) for a robot colour, then want more of it in the next two rows.
    if (c.numRobotPixels < p.robotColoursRequiredBelow) {
      c.team = Unclassified;
      for (int y = b.minY - 1, n = 0; y >= 0 && n < p.robotRowsAbove; --y, ++n) {
        int found = -1;
        for (int x = b.minX; x <= b.maxX && found < 0; ++x)
          if (isRobotColour(s.at(x, y))) found = x;
        if (found < 0) continue;
        const Colour first = s.at(found, y);
        int more = 0, lo = found, hi = found;
        for (int yy = y; yy >= std::max(0, y - 2); --yy)
          for (int x = b.minX; x <= b.maxX; ++x)
            if (s.at(x, yy) == first) {
              more += yy != y;
              lo = std::min(lo, x), hi = std::max(hi, x);
            }
        if (more >= p.robotColoursRequiredAbove) {
          c.team = first;
          // The band's whole width in those rows: stage 2 drops robots whose colours sit
          // only in the left or right fifth (a post beside them), and the first column
          // found alone is always the left-most, which dropped every robot whose band was
          // found this way (simulated frames: 2 robots of 3 at 3-4 m).
          c.robotColours = {lo, std::max(0, y - 2), hi, y};
        }
        break;
      }
    }
    // Combine with the previous robot when the colours agree (or one is unknown) and they
    // touch; an unknown colour without a neighbour is dropped.
    if (out.num > 0) {
      RobotCandidate& last = out.robots[static_cast<std::size_t>(out.num - 1)];
      if (adjacent(last.sal, c.sal) && (c.team == Unclassified || c.team == last.team)) {
        unite(last.sal, c.sal);
        uniteColours(last, c);
        last.numRobotPixels += c.numRobotPixels;
        continue;
      }
    }
    if (c.team == Unclassified) continue;
    if (out.num < RobotStage1::MAX) out.robots[static_cast<std::size_t>(out.num++)] = c;
  }
  // The regions removed above may still widen a confirmed robot they touch.
  for (int i = 0; i < numRemoved; ++i)
    for (int k = 0; k < out.num; ++k)
      if (adjacent(out.robots[static_cast<std::size_t>(k)].sal, removed[static_cast<std::size_t>(i)].sal))
        unite(out.robots[static_cast<std::size_t>(k)].sal, removed[static_cast<std::size_t>(i)].sal);
}

void detectRobotsStage2(const RobotStage1& in, const VisionFrame& det, int salRows,
                        const kinematics::CameraGeometry& g, VisionFrame& out) {
  out.numRobots = 0;
  for (int k = 0; k < in.num && out.numRobots < VisionFrame::MAX_ROBOTS; ++k) {
    const RobotCandidate& c = in.robots[static_cast<std::size_t>(k)];
    if (c.team != Red && c.team != Blue) continue;
    const ImageBox col = {c.robotColours.left * 4, c.robotColours.top * 4, c.robotColours.right * 4 + 3,
                          c.robotColours.bottom * 4 + 3};
    bool drop = false;
    // §4.13.2: blue inside a goal post is the post (goal blue and robot blue are one class).
    for (int i = 0; i < det.numPosts && c.team == Blue; ++i) {
      const ImageBox& pb = det.posts[static_cast<std::size_t>(i)].box;
      drop |= col.left >= pb.left - 4 && col.right <= pb.right + 4 && col.top >= pb.top - 4 &&
              col.bottom <= pb.bottom + 4;
    }
    // Colours all in the left or right fifth: more likely a post beside the robot.
    const int w = c.sal.right - c.sal.left + 1;
    if (c.robotColours.right >= c.robotColours.left && w >= 5)
      drop |= c.robotColours.right < c.sal.left + w / 5 || c.robotColours.left > c.sal.right - w / 5;
    // Colours inside the ball: an orange ball with reddish pixels.
    if (det.ballSeen) {
      const float r = det.ball.radiusPx;
      drop |= col.left >= det.ball.centreU - r && col.right <= det.ball.centreU + r &&
              col.top >= det.ball.centreV - r && col.bottom <= det.ball.centreV + r;
    }
    if (drop) continue;
    RobotDetection& d = out.robots[static_cast<std::size_t>(out.numRobots++)];
    d.team = c.team;
    d.box = {c.sal.left * 4, c.sal.top * 4, c.sal.right * 4 + 3, c.sal.bottom * 4 + 3};
    d.touchesBottom = c.sal.bottom >= salRows - 1;
    const float u = 0.5f * static_cast<float>(d.box.left + d.box.right), v = static_cast<float>(d.box.bottom);
    const auto rr = g.pixelToRR(u, v);
    d.rrValid = rr.has_value();
    if (rr) {
      d.rr = *rr;
      // Feet cut off by the image bottom: the true base is nearer, so widen the distance.
      const float sd = d.touchesBottom ? 0.5f * rr->distance : 0.15f * rr->distance + 50.0f;
      d.rr.var = {sd * sd, 0, 0, units::deg2rad(5) * units::deg2rad(5)};
    }
  }
}

}  // namespace vision
