// Kicks in the simulator (§6.10): distance, direction and their spread over --tries kicks.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include "Scenarios.hpp"
#include "motion/walk/KickGenerator.hpp"
#include "motion/walk/SlowWalkGenerator.hpp"

namespace motiontools {

using Body = ActionCommand::Body;

namespace {

struct Stats {
  std::vector<double> v;
  double mean() const {
    double s = 0;
    for (double x : v) s += x;
    return v.empty() ? 0 : s / static_cast<double>(v.size());
  }
  double sd() const {
    const double m = mean();
    double s = 0;
    for (double x : v) s += (x - m) * (x - m);
    return v.size() < 2 ? 0 : std::sqrt(s / static_cast<double>(v.size() - 1));
  }
  double min() const { return v.empty() ? 0 : *std::min_element(v.begin(), v.end()); }
  double max() const { return v.empty() ? 0 : *std::max_element(v.begin(), v.end()); }
};

sim::ObjectTruth ball(SimRig& rig) { return rig.world().groundTruth().at("ball"); }

}  // namespace

int kickScenario(const boost::program_options::variables_map& vm, RigOptions o) {
  const std::string kind = vm["kick"].as<std::string>();
  if (kind != "forward" && kind != "side" && kind != "backward") {
    std::fprintf(stderr, "motion_scenarios: --kick '%s': must be forward, side or backward\n", kind.c_str());
    return 2;
  }
  // KICK (the kick generator) or SLOW with power > 0.01 (SlowWalk's kick, §6.10 level 1).
  const bool back = kind == "backward";
  // The backward kick is SlowWalk's own (§6.10.2): always asked for as SLOW.
  const std::string action = back ? "slow" : vm["kick-action"].as<std::string>();
  if (action != "kick" && action != "slow") {
    std::fprintf(stderr, "motion_scenarios: --kick-action '%s': must be kick or slow\n", action.c_str());
    return 2;
  }
  const int tries = vm["tries"].as<int>();
  const double power = vm["power"].as<double>();
  const double error = vm["ball-error"].as<double>();
  const bool right = vm["foot"].as<std::string>() != "left";
  using Kind = walk::KickGenerator::Kind;
  const Kind k = kind == "forward" ? (right ? Kind::ForwardRight : Kind::ForwardLeft)
                                   : (right ? Kind::SideRight : Kind::SideLeft);
  std::array<double, 2> spot = walk::KickGenerator::ballSpot(k);
  if (back) {
    const Eigen::Vector2d b = walk::SlowWalkGenerator::backwardBallSpot(right);
    spot = {b.x(), b.y()};
  }
  std::mt19937 rng(o.seed);
  std::uniform_real_distribution<double> u(-error, error);
  Stats dist, dir, lateral;
  int falls = 0, missed = 0;
  // Room to roll: forward kicks from the own half towards +x, backward ones from the other
  // half towards -x, side kicks from the side line.
  o.x = kind == "forward" ? -2000 : back ? 2000 : 0;
  o.y = kind == "forward" || back ? 0 : (right ? 1500 : -1500);
  for (int i = 0; i < tries; ++i) {
    o.seed = static_cast<unsigned>(rng());
    SimRig rig(o);
    ActionCommand::All stand;
    stand.body.actionType = Body::STAND;
    rig.run(stand, 1.0);
    // The ball where the kick expects it (robot frame), give or take the placement error.
    const sim::ObjectTruth r = rig.truth();
    const double bx = spot[0] + u(rng), by = spot[1] + u(rng);
    const double c = std::cos(r.heading), s = std::sin(r.heading);
    rig.world().placeBall(r.x + bx * c - by * s, r.y + bx * s + by * c);
    rig.run(stand, 0.2);
    const sim::ObjectTruth b0 = ball(rig);
    ActionCommand::All kick;
    kick.body.actionType = action == "slow" ? Body::SLOW : Body::KICK;
    kick.body.forward = static_cast<std::int32_t>(std::lround(bx));
    kick.body.left = static_cast<std::int32_t>(std::lround(by));
    // Appendix A.4: the direction to kick, 0 ahead, +-pi behind.
    kick.body.turn = kind == "forward" ? 0.0f : back ? 3.14159f : (right ? -1.5708f : 1.5708f);
    kick.body.power = static_cast<float>(power);
    int ticks = 0;
    // The backward kick steps first and takes about 8 s; the others end well within 6.
    rig.run(kick, back ? 12.0 : 6.0, [&] {
      return ++ticks > 10 && !rig.tree().isActive();
    });
    bool fell = rig.fallen();
    // Stand and let the ball roll out.
    rig.run(stand, 12.0, [&] {
      fell = fell || rig.fallen();
      const sim::ObjectTruth b = ball(rig);
      return std::hypot(b.vx, b.vy) < 2;
    });
    const sim::ObjectTruth b1 = ball(rig);
    // Displacement in the robot's frame at the kick.
    const double dx = b1.x - b0.x, dy = b1.y - b0.y;
    const double fx = dx * c + dy * s, fy = -dx * s + dy * c;
    const double d = std::hypot(fx, fy);
    // The direction relative to the kick's intended one (0: straight ahead; side kicks +-90).
    const double want = kind == "forward" ? 0 : back ? M_PI : (right ? -M_PI / 2 : M_PI / 2);
    const double a = std::remainder(std::atan2(fy, fx) - want, 2 * M_PI);
    std::printf("  kick %2d: ball at (%4.0f, %4.0f) mm: rolled %5.0f mm, direction %+6.1f deg off%s\n", i + 1, bx,
                by, d, a * 180 / M_PI, fell ? " FELL" : "");
    if (fell) ++falls;
    if (d < 100) {
      ++missed;
      continue;
    }
    dist.v.push_back(d);
    dir.v.push_back(a * 180 / M_PI);
    lateral.v.push_back(d * std::sin(a));
  }
  std::printf("%s kick (%s foot%s) at power %.2f, x%d, ball within +-%.0f mm of (%.0f, %.0f): %d missed (< 10 cm), %d "
              "fall(s)\n",
              kind.c_str(), right ? "right" : "left", action == "slow" ? ", as SLOW" : "", power, tries, error, spot[0], spot[1], missed, falls);
  std::printf("  distance %.0f mm +- %.0f (sd), %.0f .. %.0f; direction %+.1f deg +- %.1f; spread across the kick "
              "%.0f mm (sd)\n",
              dist.mean(), dist.sd(), dist.min(), dist.max(), dir.mean(), dir.sd(), lateral.sd());
  return falls ? 1 : 0;
}

}  // namespace motiontools
