#include "perception/localisation/ParticleFilter.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "perception/localisation/PoseFilter.hpp"
#include "types/Coords.hpp"

namespace loc {

namespace {

constexpr std::size_t MAX_PARTICLES = 512;

// Eq 5.5 as printed: g(x, mu, var) = 1 / (2 pi var) exp(-(x - mu)^2 / (2 var)). The
// normaliser is not the standard one, but the weights are renormalised per dimension every
// cycle, so only the exponent matters.
double gauss(double x, double mu, double var) {
  return 1.0 / (2 * 3.14159265358979 * var) * std::exp(-(x - mu) * (x - mu) / (2 * var));
}

}  // namespace

ParticleFilter::ParticleFilter(const LocalisationConfig& cfg, const FieldModel& field) : cfg_(cfg), field_(field) {
  particles_.reserve(MAX_PARTICLES);
}

void ParticleFilter::start() {
  active_ = true;
  particles_.clear();
  haveIncumbent_ = false;
}

void ParticleFilter::start(const Eigen::Vector3f& incumbent) {
  start();
  haveIncumbent_ = incumbent.allFinite();
  incumbent_ = incumbent;
}

void ParticleFilter::predict(const Odometry& d) {
  if (!std::isfinite(d.forward) || !std::isfinite(d.left) || !std::isfinite(d.turn)) return;
  const auto move = [&](float& x, float& y, float& theta) {
    const float c = std::cos(theta), s = std::sin(theta);
    x += d.forward * c - d.left * s;
    y += d.forward * s + d.left * c;
    theta = units::normaliseAngle(theta + d.turn);
  };
  for (Particle& p : particles_) move(p.x, p.y, p.theta);
  if (haveIncumbent_) move(incumbent_[0], incumbent_[1], incumbent_[2]);  // until a frame generates
}

void ParticleFilter::add(float x, float y, float theta) {
  if (particles_.size() >= MAX_PARTICLES || !field_.inPlay(x, y) || !std::isfinite(theta)) return;
  particles_.push_back({x, y, units::normaliseAngle(theta), 1, 1, 1});
}

bool ParticleFilter::generate(const FrameObs& obs) {
  // Only with the generation's own particles: alone it would collapse at once, on nothing seen.
  if (!generateFromObservations(obs)) return false;
  if (haveIncumbent_) add(incumbent_[0], incumbent_[1], incumbent_[2]);
  haveIncumbent_ = false;  // once: weighed out, it is not made again
  return true;
}

bool ParticleFilter::generateFromObservations(const FrameObs& obs) {
  particles_.clear();
  // §5.5.4 priority 1: two posts give the one pose the Kalman filter would compute.
  if (obs.numPosts == 2) {
    PoseFix f;
    TwoPostCircle circle;
    if (twoPostFix(cfg_, field_, obs.posts[0], obs.posts[1], f) && (f.axes & AX_Y)) {
      add(f.pose[0], f.pose[1], f.pose[2]);
      return !particles_.empty();
    }
    // A fix without the width-wise position (far, or a distance from a post's width): the robot
    // is somewhere on the circle of the subtended angle. Particles every 100 mm along its field
    // side, each facing as the posts' bearings say; the frame's edges and the next frames pick.
    if (twoPostCircle(field_, obs.posts[0], obs.posts[1], circle)) {
      const int steps = std::clamp(static_cast<int>(2 * units::PI * circle.radius / cfg_.circleStepMm), 8,
                                   static_cast<int>(MAX_PARTICLES));
      for (int k = 0; k < steps; ++k) {
        const float a = 2 * units::PI * static_cast<float>(k) / static_cast<float>(steps);
        const Eigen::Vector2f q = circle.centre + circle.radius * Eigen::Vector2f(std::cos(a), std::sin(a));
        if ((q - circle.goalCentre).dot(circle.into) > 0) add(q.x(), q.y(), circle.headingAt(q));
      }
      if (!particles_.empty()) return true;
    }
  }
  // 2: two field edges: one particle per corner. The observed pair is ordered so that the
  // second's normal is 90 degrees anticlockwise of the first's; a corner's two edges likewise.
  if (obs.numEdges == 2) {
    const bool ccw = units::normaliseAngle(obs.edges[1].phi - obs.edges[0].phi) > 0;
    const EdgeObs& e1 = ccw ? obs.edges[0] : obs.edges[1];
    const EdgeObs& e2 = ccw ? obs.edges[1] : obs.edges[0];
    const auto& E = field_.edges();  // normals 0, pi, pi/2, -pi/2
    const int order[4] = {0, 2, 1, 3};  // anticlockwise: 0, pi/2, pi, -pi/2
    for (int k = 0; k < 4; ++k) {
      const EdgeLine& a = E[static_cast<std::size_t>(order[k])];
      const EdgeLine& b = E[static_cast<std::size_t>(order[(k + 1) % 4])];
      const float ta = a.normal - e1.phi, tb = b.normal - e2.phi;
      const float theta = std::atan2(std::sin(ta) + std::sin(tb), std::cos(ta) + std::cos(tb));
      // Each edge fixes the coordinate along its normal.
      float x = 0, y = 0;
      for (const auto& [line, e] : {std::pair{&a, &e1}, std::pair{&b, &e2}}) {
        if (line->goalLine) x = (line->c - e->d) * line->nx;
        else y = (line->c - e->d) * line->ny;
      }
      add(x, y, theta);
    }
    return !particles_.empty();
  }
  // 3: one post: a circle of particles 10 degrees apart (two circles if its side is unknown),
  // then filtered by any edge seen.
  if (obs.numPosts >= 1) {
    const PostObs& p = obs.posts[0];
    std::array<field::Point, 2> cands;
    const int nc = field_.candidates(p.colour, p.side, cands);
    for (int c = 0; c < nc; ++c)
      for (int k = 0; k < cfg_.postSegments; ++k) {
        const float a = 2 * units::PI * static_cast<float>(k) / static_cast<float>(cfg_.postSegments);
        const float x = cands[static_cast<std::size_t>(c)].x + p.d * std::cos(a);
        const float y = cands[static_cast<std::size_t>(c)].y + p.d * std::sin(a);
        // Facing the post: the bearing from the particle to the post minus its heading.
        add(x, y, std::atan2(-std::sin(a), -std::cos(a)) - p.h);
      }
    return !particles_.empty();
  }
  // 4: one edge: every edge, particles end to end every 200 mm, the measured distance inside.
  if (obs.numEdges >= 1) {
    const EdgeObs& e = obs.edges[0];
    for (const EdgeLine& line : field_.edges()) {
      const float theta = line.normal - e.phi;
      const float along = line.goalLine ? field_.halfCarpetY() : field_.halfCarpetX();
      for (float t = -along; t <= along; t += cfg_.lineStepMm) {
        const float n = line.c - e.d;  // coordinate along the normal
        if (line.goalLine) add(n * line.nx, t, theta);
        else add(t, n * line.ny, theta);
      }
    }
    return !particles_.empty();
  }
  return false;
}

// §5.5.5: a post the particle expects at (distance, heading); g_y = g_x (Eq 5.4).
void ParticleFilter::weighPost(Particle& p, const PostObs& o) const {
  std::array<field::Point, 2> cands;
  const int nc = field_.candidates(o.colour, o.side, cands);
  double bx = 0, bt = 0;
  for (int c = 0; c < nc; ++c) {  // an unknown side: both, keep the higher weight
    const float dx = cands[static_cast<std::size_t>(c)].x - p.x, dy = cands[static_cast<std::size_t>(c)].y - p.y;
    const double gx = gauss(o.d, std::hypot(dx, dy), o.varD);
    const double gt = gauss(units::normaliseAngle(o.h - (std::atan2(dy, dx) - p.theta)), 0, o.varH);
    if (0.7 * gx + 0.3 * gt > 0.7 * bx + 0.3 * bt) bx = gx, bt = gt;
  }
  p.wx *= bx;
  p.wy *= bx;
  p.wt *= bt;
}

void ParticleFilter::weighEdge(Particle& p, const EdgeObs& o) const {
  const int k = matchEdge(field_, p.theta, o);
  if (k < 0) {  // impossible from this particle: "0 weights"
    p.wx = p.wy = p.wt = 0;
    return;
  }
  const EdgeLine& line = field_.edges()[static_cast<std::size_t>(k)];
  const double g = gauss(o.d, line.distance(p.x, p.y), o.varD);
  p.wx *= g;
  p.wy *= g;
  p.wt *= gauss(units::normaliseAngle(o.phi - (line.normal - p.theta)), 0, o.varH);
}

bool ParticleFilter::update(const FrameObs& obs, Eigen::Vector3f& out) {
  if (!active_) return false;
  const bool fresh = particles_.empty();
  if (fresh && !generate(obs)) return false;
  bool observed = false;
  auto normalise = [&]() {
    double sx = 0, sy = 0, st = 0;
    for (const Particle& p : particles_) sx += p.wx, sy += p.wy, st += p.wt;
    for (Particle& p : particles_) {
      p.wx = sx > 0 ? p.wx / sx : 0;
      p.wy = sy > 0 ? p.wy / sy : 0;
      p.wt = st > 0 ? p.wt / st : 0;
    }
  };
  // Freshly made particles already agree with the observation they came from; the rest of the
  // frame filters them (a post's circle by an edge, §5.5.4). Otherwise every observation counts.
  const bool skipPosts = fresh && obs.numPosts >= 1 && obs.numEdges < 2;
  const bool skipEdges = fresh && (obs.numPosts == 0 || obs.numEdges == 2);
  if (!skipPosts)
    for (int i = 0; i < obs.numPosts; ++i) {
      for (Particle& p : particles_) weighPost(p, obs.posts[static_cast<std::size_t>(i)]);
      normalise();
      observed = true;
    }
  if (!skipEdges)
    for (int i = 0; i < obs.numEdges; ++i) {
      for (Particle& p : particles_) weighEdge(p, obs.edges[static_cast<std::size_t>(i)]);
      normalise();
      observed = true;
    }
  if (observed) {
    // Eq 5.7: limit = min(w_x, w_y, w_theta) of the best particle / N. We compare each of a
    // particle's dimensions with it: compared with the scalar weight (Eq 5.6), a particle the
    // posts rule out keeps 0.3 of an even heading weight and is never dropped.
    const auto best = std::max_element(particles_.begin(), particles_.end(),
                                       [](const Particle& a, const Particle& b) { return a.weight() < b.weight(); });
    if (best != particles_.end()) {
      const double limit = std::min({best->wx, best->wy, best->wt}) / static_cast<double>(particles_.size());
      std::erase_if(particles_, [&](const Particle& p) {
        return !std::isfinite(p.weight()) || !(std::min({p.wx, p.wy, p.wt}) >= limit) || !(p.weight() > 0);
      });
    }
  }
  if (particles_.empty()) return false;  // all gone: generate afresh next frame
  if (!observed && !fresh) return false;
  // §5.5.6 the bounding box of the particles updated this cycle.
  float x0 = std::numeric_limits<float>::max(), y0 = x0, x1 = -x0, y1 = -x0;
  for (const Particle& p : particles_) {
    x0 = std::min(x0, p.x), x1 = std::max(x1, p.x);
    y0 = std::min(y0, p.y), y1 = std::max(y1, p.y);
  }
  if (std::hypot(x1 - x0, y1 - y0) >= cfg_.collapseMm) return false;
  const auto best = std::max_element(particles_.begin(), particles_.end(),
                                     [](const Particle& a, const Particle& b) { return a.weight() < b.weight(); });
  out = {best->x, best->y, best->theta};
  stop();
  return true;
}

}  // namespace loc
