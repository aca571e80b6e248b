#include "DetectionsJson.hpp"

namespace vision::tools {

namespace {
nlohmann::json rr(const RRCoord& c) {
  return {{"distance_mm", c.distance}, {"heading_rad", c.heading},
          {"var", {c.var[0], c.var[1], c.var[2], c.var[3]}}};
}
}  // namespace

const char* sideName(PostSide s) {
  return s == PostSide::Left ? "left" : s == PostSide::Right ? "right" : "either";
}

nlohmann::json toJson(const VisionFrame& f) {
  nlohmann::json j;
  j["camera"] = kinematics::cameraName(f.camera);
  j["timestamp_us"] = f.timestampUs;
  if (f.ballSeen) {
    const BallDetection& b = f.ball;
    j["ball"] = {{"u", b.centreU}, {"v", b.centreV}, {"radius_px", b.radiusPx},
                 {"edge_points", b.edgePoints}, {"radius_distance_mm", b.radiusDistanceMm},
                 {"rr_valid", b.rrValid}, {"rr", rr(b.rr)}};
  } else {
    j["ball"] = nullptr;
  }
  j["posts"] = nlohmann::json::array();
  for (int i = 0; i < f.numPosts; ++i) {
    const PostDetection& p = f.posts[static_cast<std::size_t>(i)];
    j["posts"].push_back({{"colour", colourNames[p.colour]}, {"side", sideName(p.side)},
                          {"left", p.box.left}, {"right", p.box.right}, {"top", p.box.top},
                          {"bottom", p.box.bottom}, {"base_u", 0.5 * (p.box.left + p.box.right)},
                          {"base_v", p.box.bottom}, {"bottom_seen", p.bottomSeen},
                          {"top_seen", p.topSeen}, {"distance_from_width", p.distanceFromWidth},
                          {"rr", rr(p.rr)}});
  }
  j["field_edges"] = nlohmann::json::array();
  for (int i = 0; i < f.numEdges; ++i) {
    const FieldEdgeLine& e = f.edges[static_cast<std::size_t>(i)];
    nlohmann::json je = {{"t1", e.t1}, {"t2", e.t2}, {"t3", e.t3}, {"inliers", e.inliers}};
    if (e.groundValid) je["rr"] = rr(e.rr);
    j["field_edges"].push_back(je);
  }
  j["field_line_points"] = nlohmann::json::array();
  for (int i = 0; i < f.numLinePoints; ++i) {
    const FieldLinePoint& p = f.linePoints[static_cast<std::size_t>(i)];
    j["field_line_points"].push_back({{"u", p.u}, {"v", p.v}, {"rr", rr(p.rr)}});
  }
  j["robots"] = nlohmann::json::array();
  for (int i = 0; i < f.numRobots; ++i) {
    const RobotDetection& r = f.robots[static_cast<std::size_t>(i)];
    nlohmann::json jr = {{"team", colourNames[r.team]}, {"left", r.box.left}, {"right", r.box.right},
                         {"top", r.box.top}, {"bottom", r.box.bottom}, {"touches_bottom", r.touchesBottom}};
    if (r.rrValid) jr["rr"] = rr(r.rr);
    j["robots"].push_back(jr);
  }
  return j;
}

}  // namespace vision::tools
