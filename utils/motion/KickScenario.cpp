// Kicks in the simulator (§6.10): distance, direction and their spread over --tries kicks.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include "KickTrial.hpp"
#include "Scenarios.hpp"

namespace motiontools {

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

}  // namespace

int kickScenario(const boost::program_options::variables_map& vm, RigOptions o) {
  KickSpec k;
  try {
    k.kind = kickKind(vm["kick"].as<std::string>(), "motion_scenarios: --kick");
    // KICK (the kick generator) or SLOW with power > 0.01 (SlowWalk's kick, §6.10 level 1);
    // the backward kick is SlowWalk's own (§6.10.2): always asked for as SLOW.
    k.asSlow = k.kind == KickSpec::Kind::Backward ||
               kickAsSlow(vm["kick-action"].as<std::string>(), "motion_scenarios: --kick-action");
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  }
  const int tries = vm["tries"].as<int>();
  k.power = vm["power"].as<double>();
  k.ballErrorMm = vm["ball-error"].as<double>();
  k.rightFoot = vm["foot"].as<std::string>() != "left";
  const std::string kind = vm["kick"].as<std::string>();
  const std::array<double, 2> spot = kickBallSpot(k);
  std::mt19937 rng(o.seed);
  Stats dist, dir, lateral;
  int falls = 0, missed = 0;
  for (int i = 0; i < tries; ++i) {
    const KickResult r = runKickTrial(o, k, rng);
    std::printf("  kick %2d: ball at (%4.0f, %4.0f) mm: rolled %5.0f mm, direction %+6.1f deg off%s\n", i + 1, r.bx,
                r.by, r.distanceMm, r.directionDeg, r.fell ? " FELL" : "");
    if (r.fell) ++falls;
    if (r.distanceMm < 100) {
      ++missed;
      continue;
    }
    dist.v.push_back(r.distanceMm);
    dir.v.push_back(r.directionDeg);
    lateral.v.push_back(r.distanceMm * std::sin(r.directionDeg * M_PI / 180));
  }
  std::printf("%s kick (%s foot%s) at power %.2f, x%d, ball within +-%.0f mm of (%.0f, %.0f): %d missed (< 10 cm), %d "
              "fall(s)\n",
              kind.c_str(), k.rightFoot ? "right" : "left", k.asSlow ? ", as SLOW" : "", k.power, tries, k.ballErrorMm,
              spot[0], spot[1], missed, falls);
  std::printf("  distance %.0f mm +- %.0f (sd), %.0f .. %.0f; direction %+.1f deg +- %.1f; spread across the kick "
              "%.0f mm (sd)\n",
              dist.mean(), dist.sd(), dist.min(), dist.max(), dir.mean(), dir.sd(), lateral.sd());
  return falls ? 1 : 0;
}

}  // namespace motiontools
