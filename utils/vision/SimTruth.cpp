#include "SimTruth.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace vision::tools {

namespace {

std::string stats(std::vector<float> v, const char* unit) {
  if (v.empty()) return "n/a";
  std::sort(v.begin(), v.end());
  char buf[160];
  std::snprintf(buf, sizeof buf, "median %.1f%s, p95 %.1f%s, max %.1f%s (n %zu)", v[v.size() / 2], unit,
                v[std::min(v.size() - 1, v.size() * 95 / 100)], unit, v.back(), unit, v.size());
  return buf;
}

double pct(int a, int b) { return b ? 100.0 * a / b : 0.0; }

}  // namespace

// The camera's pose robot-relative (Appendix A.2) from MuJoCo's: its rotation's columns are
// the camera's right, up and backward axes in the world; vision's are forward (optical
// axis), left and up.
kinematics::CameraGeometry cameraGeometryFromSim(const sim::CameraPose& cp, const AbsCoord& me, kinematics::Camera cam) {
  const float c = std::cos(me.theta), s = std::sin(me.theta);
  using kinematics::Point3;
  auto toRobot = [&](double x, double y, double z) -> Point3 {
    return {static_cast<float>(c * x + s * y), static_cast<float>(-s * x + c * y), static_cast<float>(z)};
  };
  const auto& R = cp.rotation;
  const Point3 fwd = toRobot(-R[2], -R[5], -R[8]), left = toRobot(-R[0], -R[3], -R[6]), up = toRobot(R[1], R[4], R[7]);
  kinematics::RigidTransform T;
  const Point3 axes[3] = {fwd, left, up};
  for (int k = 0; k < 3; ++k) {
    T.R[0][static_cast<std::size_t>(k)] = axes[k].x;
    T.R[1][static_cast<std::size_t>(k)] = axes[k].y;
    T.R[2][static_cast<std::size_t>(k)] = axes[k].z;
  }
  T.t = kinematics::fieldToRobot(me, {static_cast<float>(cp.position[0] * 1000), static_cast<float>(cp.position[1] * 1000),
                                      static_cast<float>(cp.position[2] * 1000)});
  kinematics::CameraIntrinsics intr;
  intr.width = cp.width;
  intr.height = cp.height;
  intr.horizontalFovRad = static_cast<float>(2 * std::atan(0.5 * cp.width / cp.focalPx));
  kinematics::CameraGeometry g;
  kinematics::setCameraPose(g, cam, intr, T);
  return g;
}

std::string simReport(const std::vector<SimFrameTruth>& truth, const std::map<std::string, VisionFrame>& dets) {
  std::string s;
  char buf[512];
  // Ball: recall and distance error (kinematics on the centre, §4.14.3) per range of the true
  // ground distance; the issue asks for under 10% out to 3 m.
  constexpr int BINS = 5;
  const float edges[BINS + 1] = {0, 1000, 2000, 3000, 4000, 1e9f};
  std::vector<float> relErr[BINS], relRadius[BINS];
  int whole[BINS] = {}, found[BINS] = {};
  for (const SimFrameTruth& t : truth) {
    const auto it = dets.find(t.name);
    if (it == dets.end() || t.labels.ball != FrameLabels::Ball::Whole) continue;
    int b = 0;
    while (b + 1 < BINS && t.ballDistanceMm >= edges[b + 1]) ++b;
    ++whole[b];
    const VisionFrame& d = it->second;
    if (!d.ballSeen || std::hypot(d.ball.centreU - t.labels.ballU, d.ball.centreV - t.labels.ballV) > std::max(t.labels.ballR, 4.0f))
      continue;
    ++found[b];
    relErr[b].push_back(100.0f * std::abs(d.ball.rr.distance - t.ballDistanceMm) / t.ballDistanceMm);
    relRadius[b].push_back(100.0f * std::abs(d.ball.radiusDistanceMm - t.ballDistanceMm) / t.ballDistanceMm);
  }
  s += "ball distance error by true distance (kinematic | from the radius), relative:\n";
  for (int b = 0; b < BINS; ++b) {
    if (!whole[b]) continue;
    std::snprintf(buf, sizeof buf, "  %4.1f-%s m: found %d/%d, kinematic %s | radius %s\n", edges[b] / 1000,
                  b + 1 < BINS ? std::to_string(static_cast<int>(edges[b + 1] / 1000)).c_str() : "inf", found[b], whole[b],
                  stats(relErr[b], "%").c_str(), stats(relRadius[b], "%").c_str());
    s += buf;
  }
  // Posts (§4.15.4): of the posts matched to a labelled one, how many got a side at all
  // (a lone post whose crossbar is out of view is honestly "either").
  int postSideRight = 0, postSideWrong = 0, postEither = 0;
  for (const SimFrameTruth& t : truth) {
    const auto it = dets.find(t.name);
    if (it == dets.end() || !t.labels.postsJudged) continue;
    const VisionFrame& d = it->second;
    for (int i = 0; i < d.numPosts; ++i) {
      const PostDetection& p = d.posts[static_cast<std::size_t>(i)];
      const float u = 0.5f * static_cast<float>(p.box.left + p.box.right), v = static_cast<float>(p.box.bottom);
      const FrameLabels::Post* best = nullptr;
      float bestErr = 30;
      for (const auto& l : t.labels.posts)
        if (l.colour == p.colour && std::hypot(u - l.u, v - l.v) < bestErr) bestErr = std::hypot(u - l.u, v - l.v), best = &l;
      if (!best) continue;
      if (p.side == PostSide::Either) ++postEither;
      else if (p.side == best->side) ++postSideRight;
      else ++postSideWrong;
    }
  }
  std::snprintf(buf, sizeof buf, "post sides: right %d, wrong %d, either (undecided) %d\n", postSideRight, postSideWrong, postEither);
  s += buf;
  // Robots (§4.13): a judged robot is found if a detection's box spans its feet column and
  // reaches down near its feet; a detection is right if it spans any robot in view.
  int judged = 0, robotsFound = 0, teamRight = 0, reported = 0, matchedDet = 0;
  std::vector<float> robotErr;
  for (const SimFrameTruth& t : truth) {
    const auto it = dets.find(t.name);
    if (it == dets.end()) continue;
    const VisionFrame& d = it->second;
    auto spans = [](const RobotDetection& r, const TruthRobot& tr) {
      const float pad = std::max(15.0f, 0.25f * static_cast<float>(r.box.right - r.box.left));
      return tr.u >= static_cast<float>(r.box.left) - pad && tr.u <= static_cast<float>(r.box.right) + pad &&
             static_cast<float>(r.box.bottom) >= tr.vTop && static_cast<float>(r.box.top) <= tr.vFeet;
    };
    reported += d.numRobots;
    for (int i = 0; i < d.numRobots; ++i) {
      bool any = false;
      for (const TruthRobot& tr : t.robots) any |= spans(d.robots[static_cast<std::size_t>(i)], tr);
      matchedDet += any;
    }
    for (const TruthRobot& tr : t.robots) {
      if (!tr.judged) continue;
      ++judged;
      for (int i = 0; i < d.numRobots; ++i) {
        const RobotDetection& r = d.robots[static_cast<std::size_t>(i)];
        if (!spans(r, tr)) continue;
        ++robotsFound;
        teamRight += r.team == tr.team;
        if (r.rrValid && !r.touchesBottom) robotErr.push_back(100.0f * std::abs(r.rr.distance - tr.distanceMm) / tr.distanceMm);
        break;
      }
    }
  }
  std::snprintf(buf, sizeof buf,
                "robots: recall %d/%d = %.1f%%, precision %d/%d = %.1f%%, team right %d/%d, distance error %s\n",
                robotsFound, judged, pct(robotsFound, judged), matchedDet, reported, pct(matchedDet, reported), teamRight,
                robotsFound, stats(robotErr, "%").c_str());
  s += buf;
  return s;
}

}  // namespace vision::tools
