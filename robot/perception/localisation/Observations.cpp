#include "perception/localisation/Observations.hpp"

#include <algorithm>
#include <cmath>

#include "types/Coords.hpp"

namespace loc {

namespace {

constexpr float MAX_RANGE_MM = 12000;  // further than any two points on a field

bool finite(float v) { return std::isfinite(v); }
bool goodRr(const RRCoord& rr) {
  return finite(rr.distance) && finite(rr.heading) && rr.distance > 0 && rr.distance < MAX_RANGE_MM &&
         finite(rr.var[0]) && finite(rr.var[3]) && rr.var[0] >= 0 && rr.var[3] >= 0;
}
float sq(float v) { return v * v; }

}  // namespace

int sanitise(const vision::VisionFrame& f, const LocalisationConfig& cfg, FrameObs& out) {
  int bad = 0;
  out = FrameObs{};
  out.stampUs = f.timestampUs;
  const int np = std::clamp(f.numPosts, 0, vision::VisionFrame::MAX_POSTS);
  for (int i = 0; i < np; ++i) {
    const vision::PostDetection& p = f.posts[static_cast<std::size_t>(i)];
    if (!goodRr(p.rr) || (p.colour != vision::Blue && p.colour != vision::Yellow) ||
        (p.side != vision::PostSide::Left && p.side != vision::PostSide::Right && p.side != vision::PostSide::Either)) {
      ++bad;
      continue;
    }
    PostObs& o = out.posts[static_cast<std::size_t>(out.numPosts++)];
    o.colour = p.colour;
    o.side = p.side;
    o.d = p.rr.distance;
    o.dFromWidth = p.distanceFromWidth;
    o.h = units::normaliseAngle(p.rr.heading);
    o.varD = p.rr.var[0] + sq(cfg.postSdMm);
    o.varH = p.rr.var[3] + sq(units::deg2rad(cfg.postSdDeg));
  }
  // Two posts of different colours cannot be seen at once on a legal field: keep neither.
  if (out.numPosts == 2 && out.posts[0].colour != out.posts[1].colour) {
    out.numPosts = 0;
    bad += 2;
  }
  const int ne = std::clamp(f.numEdges, 0, vision::VisionFrame::MAX_EDGES);
  for (int i = 0; i < ne; ++i) {
    const vision::FieldEdgeLine& e = f.edges[static_cast<std::size_t>(i)];
    if (!e.groundValid) continue;
    if (!goodRr(e.rr)) {
      ++bad;
      continue;
    }
    // §5.4.2: the edge of the green at a post's foot is the post, not the field's end.
    const float ux = std::cos(e.rr.heading), uy = std::sin(e.rr.heading);
    bool postBase = false;
    for (int k = 0; k < out.numPosts; ++k) {
      const PostObs& p = out.posts[static_cast<std::size_t>(k)];
      const float px = p.d * std::cos(p.h), py = p.d * std::sin(p.h);
      if (std::abs(px * ux + py * uy - e.rr.distance) < cfg.edgePostMinMm) postBase = true;
    }
    if (postBase) continue;
    EdgeObs& o = out.edges[static_cast<std::size_t>(out.numEdges++)];
    o.d = e.rr.distance;
    o.phi = units::normaliseAngle(e.rr.heading);
    o.varD = e.rr.var[0] + sq(cfg.edgeSdMm);
    o.varH = e.rr.var[3] + sq(units::deg2rad(cfg.edgeSdDeg + cfg.edgeSdDegPerM * e.rr.distance * 1e-3f));
  }
  // Two field edges seen together meet at a corner: their normals are about 90 degrees apart.
  if (out.numEdges == 2) {
    const float diff = std::abs(units::normaliseAngle(out.edges[0].phi - out.edges[1].phi));
    if (std::abs(diff - units::PI / 2) > units::deg2rad(30)) out.numEdges = 0;
  }
  const int nl = std::clamp(f.numLinePoints, 0, vision::VisionFrame::MAX_FIELD_LINE_POINTS);
  for (int i = 0; i < nl; ++i) {
    const RRCoord& rr = f.linePoints[static_cast<std::size_t>(i)].rr;
    if (!finite(rr.distance) || !finite(rr.heading) || rr.distance < 0 || rr.distance > MAX_RANGE_MM) {
      ++bad;
      continue;
    }
    out.linePoints[static_cast<std::size_t>(out.numLinePoints++)] = {rr.x(), rr.y()};
  }
  return bad;
}

}  // namespace loc
