// Constructed observations for the localisation tests and the benchmark: what a robot at a
// known field pose would see (posts, field edges, field-line points, the ball), with optional
// Gaussian noise, in the VisionFrame form vision publishes.
#pragma once

#include <cmath>
#include <random>
#include <vector>

#include "perception/localisation/FieldModel.hpp"
#include "perception/vision/VisionTypes.hpp"
#include "types/Coords.hpp"
#include "types/FieldGeometry.hpp"

namespace synth {

struct Pose {
  float x, y, theta;
};

struct View {
  float halfFovRad = units::deg2rad(30);  // posts and line points within this of the view direction
  float headYaw = 0;                      // rad: where the camera looks, relative to the body
  float maxPostMm = 6000;
  float maxEdgeMm = 6000;
  float maxLineMm = 3000;
  bool posts = true, edges = true, lines = true;
  float noiseMm = 0, noiseRad = 0;  // sd of the added noise (distance, heading)
};

inline RRCoord toRr(const Pose& p, float x, float y) {
  RRCoord r;
  r.distance = std::hypot(x - p.x, y - p.y);
  r.heading = units::normaliseAngle(std::atan2(y - p.y, x - p.x) - p.theta);
  return r;
}

class Scene {
 public:
  explicit Scene(const loc::FieldModel& field, unsigned seed = 1) : field_(field), rng_(seed) {}

  vision::VisionFrame frame(const Pose& p, const View& v, std::int64_t stampUs = 0) {
    vision::VisionFrame f;
    f.timestampUs = stampUs;
    if (v.posts) addPosts(p, v, f);
    if (v.edges) addEdges(p, v, f);
    if (v.lines) addLines(p, v, f);
    return f;
  }

  void addBall(const Pose& p, float bx, float by, vision::VisionFrame& f, float noiseMm = 0) {
    f.ballSeen = true;
    f.ball.rrValid = true;
    f.ball.rr = toRr(p, bx + noise(noiseMm), by + noise(noiseMm));
    const float sd = 20 + 0.05f * f.ball.rr.distance;
    f.ball.rr.var = {sd * sd, 0, 0, 0.02f * 0.02f};
  }

  float noise(float sd) { return sd > 0 ? std::normal_distribution<float>(0, sd)(rng_) : 0; }

 private:
  void addPosts(const Pose& p, const View& v, vision::VisionFrame& f) {
    for (vision::Colour c : {vision::Yellow, vision::Blue}) {
      int n = 0;
      vision::PostDetection d[2];
      for (vision::PostSide s : {vision::PostSide::Left, vision::PostSide::Right}) {
        const field::Point post = field_.post(c, s);
        RRCoord rr = toRr(p, post.x, post.y);
        if (std::abs(units::normaliseAngle(rr.heading - v.headYaw)) > v.halfFovRad || rr.distance > v.maxPostMm) continue;
        rr.distance += noise(v.noiseMm);
        rr.heading += noise(v.noiseRad);
        const float sd = 100 + 0.1f * rr.distance;
        rr.var = {sd * sd, 0, 0, 0.0004f};
        d[n].colour = c;
        d[n].side = s;
        d[n].rr = rr;
        ++n;
      }
      if (n == 1) d[0].side = vision::PostSide::Either;  // a lone post's side is unknown
      for (int i = 0; i < n && f.numPosts < vision::VisionFrame::MAX_POSTS; ++i) f.posts[static_cast<std::size_t>(f.numPosts++)] = d[i];
    }
  }
  void addEdges(const Pose& p, const View& v, vision::VisionFrame& f) {
    for (const loc::EdgeLine& e : field_.edges()) {
      const float d = e.distance(p.x, p.y);
      const float phi = units::normaliseAngle(e.normal - p.theta);
      if (d <= 0 || d > v.maxEdgeMm || std::abs(units::normaliseAngle(phi - v.headYaw)) > units::deg2rad(50)) continue;
      if (f.numEdges == vision::VisionFrame::MAX_EDGES) break;
      vision::FieldEdgeLine& out = f.edges[static_cast<std::size_t>(f.numEdges++)];
      out.groundValid = true;
      out.rr.distance = d + noise(v.noiseMm);
      out.rr.heading = phi + noise(v.noiseRad);
      const float sd = 0.1f * d + 50;
      out.rr.var = {sd * sd, 0, 0, 0.05f * 0.05f};
    }
  }
  void addLines(const Pose& p, const View& v, vision::VisionFrame& f) {
    std::vector<RRCoord> seen;
    auto consider = [&](float x, float y) {
      const RRCoord rr = toRr(p, x, y);
      if (std::abs(units::normaliseAngle(rr.heading - v.headYaw)) > v.halfFovRad || rr.distance > v.maxLineMm ||
          rr.distance < 200)
        return;
      seen.push_back(rr);
    };
    for (const field::LineSegment& s : field::lineSegments()) {
      const float len = std::hypot(s.x2 - s.x1, s.y2 - s.y1);
      for (float t = 0; t <= len; t += 100) consider(s.x1 + (s.x2 - s.x1) * t / len, s.y1 + (s.y2 - s.y1) * t / len);
    }
    for (int k = 0; k < 64; ++k) {
      const float a = 2 * units::PI * static_cast<float>(k) / 64;
      consider(field::CENTER_CIRCLE_RADIUS * std::cos(a), field::CENTER_CIRCLE_RADIUS * std::sin(a));
    }
    // As vision caps them: an even spread of at most MAX_FIELD_LINE_POINTS.
    const std::size_t n = std::min<std::size_t>(seen.size(), vision::VisionFrame::MAX_FIELD_LINE_POINTS);
    for (std::size_t i = 0; i < n; ++i) {
      RRCoord rr = seen[i * seen.size() / n];
      rr.distance += noise(v.noiseMm * 0.3f);
      rr.heading += noise(v.noiseRad);
      f.linePoints[static_cast<std::size_t>(f.numLinePoints++)].rr = rr;
    }
  }

  const loc::FieldModel& field_;
  std::mt19937 rng_;
};

}  // namespace synth
