// One kick in the simulator (§6.10), shared by `motion_scenarios kick` and variation_bench:
// the robot stands 1 s, the ball is put where the kick expects it (give or take the placement
// error), the kick is asked for as KICK (the kick generator) or as SLOW with power (SlowWalk's
// kick, §6.10 level 1; the backward kick is always SLOW, §6.10.2), then the robot stands while
// the ball rolls out.
#pragma once

#include <array>
#include <random>
#include <stdexcept>
#include <string>

#include "SimRig.hpp"

namespace motiontools {

struct KickSpec {
  enum class Kind { Forward, Side, Backward } kind = Kind::Forward;
  bool rightFoot = true;
  bool asSlow = false;      // SLOW with power instead of KICK (always for Backward)
  double power = 1;         // §6.10.1, 0..1
  double ballErrorMm = 15;  // the ball within +- this of its spot in x and y
};

// "forward" | "side" | "backward"; throws std::invalid_argument naming `what` otherwise.
KickSpec::Kind kickKind(const std::string& name, const std::string& what);
// "kick" | "slow": SLOW with power?; throws naming `what` otherwise.
bool kickAsSlow(const std::string& name, const std::string& what);
std::string kickName(const KickSpec& k);  // "forward", "side/slow", "backward/left", ...

// Where the kick expects the ball, mm in the robot frame: the kick generator's spot (§6.10.1)
// or, for the backward kick, SlowWalk's (§6.10.2). Also what `motion_scenarios kick` reports.
std::array<double, 2> kickBallSpot(const KickSpec& k);

struct KickResult {
  double bx = 0, by = 0;    // mm, robot frame: where the ball was put
  double distanceMm = 0;    // how far it rolled
  double directionDeg = 0;  // off the kick's intended direction (0 ahead, side +-90, back 180)
  bool fell = false;        // during the kick or while the ball rolled out
};

// One kick; `o.x`, `o.y` are set to the kick's room to roll, `o.seed` (the sensor noise) and
// the ball's placement error are drawn from `rng` (in that order, as `motion_scenarios kick`).
KickResult runKickTrial(RigOptions o, const KickSpec& k, std::mt19937& rng);

}  // namespace motiontools
