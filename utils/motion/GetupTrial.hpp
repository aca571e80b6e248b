// One get-up trial in the simulator (§6.11, §7.4), shared by `motion_scenarios getup`,
// getup_tool and the motion tests: the robot stands 1 s under the fall guard's tree, is pushed
// at the chest, the guard detects the fall and plays the matching .pos script, then the stand.
// Also the static set-down of a keyframe pose the tool uses to design the squats.
#pragma once

#include <mujoco/mujoco.h>

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "SimConfig.hpp"
#include "motion/generator/PosFile.hpp"
#include "types/body.hpp"

namespace motiontools {

struct GetupScripts {
  std::vector<Keyframe> front, back;
};
// config/pos's getupFront.pos and getupBack.pos in `posDir`.
GetupScripts loadGetupScripts(const std::string& posDir);

// What varies between tries: the sensor noise's seed and the push (N s, world frame, over 0.1 s).
struct TrialCondition {
  unsigned sensorSeed = 1;
  double pushX = 4, pushY = 0;
};
// The conditions of `motion_scenarios getup --seed seed --tries tries`: forwards 3-5 N s for
// the front, backwards for the back, up to 1 N s sideways. `sideways`: the same pushes turned
// 90 degrees, onto the robot's left side (front) or its right (back), where the fall guard
// rolls it over with the back get-up (§7.4 has no get-up from a side).
std::vector<TrialCondition> scenarioConditions(unsigned seed, int tries, bool front, bool sideways = false);

struct TrialOptions {
  double timeout = 20;       // s after the push
  double standFor = 2;       // s upright (not fallen, torso above 25 cm) that count as standing
  double stableFor = 3;      // s more that it must not fall again
  bool sensorNoise = true;   // §6.14
  bool verbose = false;      // print each keyframe's end (getup_tool play)
  int onlySide = 0;          // +1/-1: stop early (failed) if it lands on the other side (search)
  // Issue 16: the simulator (profile, latencies, models; default config/simulator/spl2010.cfg)
  // and the robot's variation seed (0 nominal).
  std::optional<sim::SimConfig> config;
  unsigned robotSeed = 0;
};

struct TrialResult {
  bool stood = false;     // stood up and stayed up for stableFor
  double tUp = -1;        // s after the push when it was up for good
  int landed = 0;         // +1 front, -1 back, 0 a side (first time it was down)
  int getups = 0;         // get-ups the guard started
  double score = 0;       // for the search: 10 - tUp/10 if stood, else 0..2: how high, upright, over its feet and (rolling) prone it got
};

TrialResult runGetupTrial(const GetupScripts& scripts, const TrialCondition& c, const TrialOptions& o);

// A keyframe's angles set down with the left sole flat on the carpet (static, no dynamics).
struct StaticPose {
  double torsoZ = 0, pitchDeg = 0, rollDeg = 0;  // m, torso pitch (forward +) and roll
  double comZ = 0;
  double rightSoleDz = 0, rightSoleTiltDeg = 0;  // the right sole above the left; each sole's tilt
  double comMargin = 0;         // m: CoM inside (+) the convex hull of the two soles, or outside (-)
  double comAheadOfCentre = 0;  // m: CoM ahead of the hull's centroid, along the torso's heading
  double handZ = 0, handAhead = 0;  // m: the lower hand's lowest point, and how far ahead of the CoM
  double shoulderZ = 0;
  double kneeGap = 0;  // m between the knees (the shins' tops): the model has no self-collision
};
StaticPose staticPose(const mjModel* m, mjData* scratch, const std::array<float, body::Joints::NUM>& angles);

}  // namespace motiontools
