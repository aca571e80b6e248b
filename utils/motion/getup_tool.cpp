// getup_tool: designs and checks the get-up scripts (§6.11) in the simulator.
//
//   getup_tool pose --pos config/pos/getupFront.pos --line 7
//       the pose of one keyframe set down statically with the left sole flat on the carpet:
//       centre of mass over the support polygon of the two soles, torso height and pitch
//   getup_tool squat --angles "21 angles" [--hand-z 0] [--min-pitch 0] [--max-pitch 90]
//       a random search from that pose for a flat-footed one with the centre of mass inside the
//       soles' hull (hands down to --hand-z, torso pitch within the bounds, knees apart)
//   getup_tool arm --angles "21 angles"
//       the left shoulder, elbow and hand tip in the torso frame (where an arm meets the carpet)
//   getup_tool play --side front [--pos FILE] [--tries 4] [--seed 1]
//       the fall guard's tree plays the script after a push, as `motion_scenarios getup` does;
//       at each keyframe's end: torso height, pitch and roll, what touches the carpet, the
//       centre of mass against the convex hull of the contacts, and the joints at their
//       torque limit
//   getup_tool search --side front --pos FILE --out FILE [--from 5] [--iters 300] [--tries 4]
//       a random coordinate search over the keyframes from --from on (angles mirrored left to
//       right, durations), each candidate scored over --tries pushes in the physics; the best
//       script so far is written to --out. --holds varies the keyframes' holds too (wait until
//       the joints arrive, issue 16); --robots 2,3,5 scores on those variation seeds
//
// The trials are those of motion_scenarios getup (GetupScenario.cpp): stand 1 s under the tree,
// a 3-5 N s push at the chest, the tree's fall guard picks the get-up; success is standing (not
// fallen, torso above 25 cm) for 2 s and still standing 3 s later.
#include <mujoco/mujoco.h>

#include <algorithm>
#include <boost/program_options.hpp>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>
#include <random>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "GetupTrial.hpp"
#include "SimRig.hpp"
#include "WorldSetup.hpp"
#include "motion/generator/PosFile.hpp"
#include "motion/generator/Poses.hpp"
#include "types/Coords.hpp"
#include "utils/llog.hpp"

namespace po = boost::program_options;
using namespace motiontools;
namespace J = body::Joints;

namespace {

std::string scriptText(const std::vector<Keyframe>& s) {
  std::ostringstream o;
  o << "# HY HP LSP LSR LEY LER LHYP LHR LHP LKP LAP LAR RHR RHP RKP RAP RAR RSP RSR REY RER DUR(ms) [STIFFNESS]\n";
  for (const Keyframe& k : s) {
    for (std::size_t j = 0; j < J::NUM; ++j) {
      char b[16];
      std::snprintf(b, sizeof b, "%.0f ", units::rad2deg(k.angles[j]) + 0.0);
      o << b;
    }
    o << std::lround(k.durationMs);
    if (k.stiffness != 1.0f || k.holdMs > 0) o << ' ' << k.stiffness;
    if (k.holdMs > 0) o << ' ' << std::lround(k.holdMs);
    o << '\n';
  }
  return o.str();
}

void mirror(Keyframe& k);

// ---- pose: one keyframe set down statically ----

int pose(const po::variables_map& vm) {
  const std::vector<Keyframe> s = vm.count("angles") ? parsePos(vm["angles"].as<std::string>() + " 100", "--angles")
                                                     : loadPosFile(vm["pos"].as<std::string>());
  const int line = vm.count("angles") ? 1 : vm["line"].as<int>();
  if (line < 1 || line > static_cast<int>(s.size())) {
    std::fprintf(stderr, "getup_tool: --line %d: the script has %zu keyframes\n", line, s.size());
    return 2;
  }
  sim::SimConfig config = sim::loadSimulatorConfig(sim::defaultConfigPath());
  sim::RobotSetup r;
  sim::SimWorld w(config, {r});
  const mjModel* m = w.model();
  mjData* d = mj_makeData(m);
  const StaticPose p = staticPose(m, d, s[static_cast<std::size_t>(line - 1)].angles);
  mj_deleteData(d);
  std::printf("keyframe %d set down on its soles: torso %.0f mm high, pitch %.0f deg, roll %.0f deg\n", line,
              p.torsoZ * 1000, p.pitchDeg, p.rollDeg);
  std::printf("  soles tilted %.0f deg each, the right %.0f mm above the left; centre of mass %.0f mm high\n",
              p.rightSoleTiltDeg, p.rightSoleDz * 1000, p.comZ * 1000);
  std::printf("  centre of mass %+.0f mm inside the soles' hull (negative: outside), %.0f mm ahead of the hull's "
              "centre\n", p.comMargin * 1000, p.comAheadOfCentre * 1000);
  std::printf("  shoulders %.0f mm high, the lower hand %.0f mm above the carpet, %.0f mm ahead of the centre of mass;"
              " knees %.0f mm apart\n", p.shoulderZ * 1000, p.handZ * 1000, p.handAhead * 1000, p.kneeGap * 1000);
  return 0;
}

// ---- arm: where the left elbow and hand are in the torso frame (x forward, z up) ----

int arm(const po::variables_map& vm) {
  const std::vector<Keyframe> s = parsePos(vm["angles"].as<std::string>() + " 100", "--angles");
  sim::SimConfig config = sim::loadSimulatorConfig(sim::defaultConfigPath());
  sim::RobotSetup r;
  sim::SimWorld w(config, {r});
  const mjModel* m = w.model();
  mjData* d = mj_makeData(m);
  staticPose(m, d, s[0].angles);  // sets the joints, the torso at the origin unrotated
  const int torso = mj_name2id(m, mjOBJ_BODY, "r0/torso");
  const mjtNum* t = d->xpos + 3 * torso;
  for (const char* b : {"r0/LShoulder", "r0/LForeArm", "r0/l_wrist"}) {
    const int id = mj_name2id(m, mjOBJ_BODY, b);
    const mjtNum* R = d->xmat + 9 * id;
    const double tip = std::string(b) == "r0/l_wrist" ? 0.055 : 0;
    std::printf("%-14s x %+6.0f y %+6.0f z %+6.0f mm (torso frame)\n", b + 3, (d->xpos[3 * id] + R[0] * tip - t[0]) * 1000,
                (d->xpos[3 * id + 1] + R[3] * tip - t[1]) * 1000, (d->xpos[3 * id + 2] + R[6] * tip - t[2]) * 1000);
  }
  mj_deleteData(d);
  return 0;
}

// ---- squat: a static search for a flat-footed pose with the centre of mass over the soles ----

// Penalised objective: the CoM's margin inside the soles' hull, the soles flat, the hands
// down to the carpet (--hand-z) ahead of the CoM, the torso pitched at least --min-pitch.
double squatCost(const StaticPose& p, double handZ, double minPitch, double maxPitch) {
  double c = -p.comMargin;
  c += 0.005 * std::max(0.0, p.pitchDeg - maxPitch);
  c += 2 * std::max(0.0, 0.075 - p.kneeGap);  // the knees' capsules (30 mm) clear of each other
  c += 0.01 * std::max(0.0, p.rightSoleTiltDeg - 2);
  c += 2 * std::max(0.0, p.handZ - handZ);
  c += 0.005 * std::max(0.0, minPitch - p.pitchDeg);
  c += 2 * std::max(0.0, -p.handZ - 0.01);  // not through the carpet either
  return c;
}

int squat(const po::variables_map& vm) {
  std::vector<Keyframe> s = vm.count("angles") ? parsePos(vm["angles"].as<std::string>() + " 100", "--angles")
                                               : loadPosFile(vm["pos"].as<std::string>());
  Keyframe k = s[static_cast<std::size_t>(vm.count("angles") ? 0 : vm["line"].as<int>() - 1)];
  sim::SimConfig config = sim::loadSimulatorConfig(sim::defaultConfigPath());
  sim::RobotSetup r;
  sim::SimWorld w(config, {r});
  const mjModel* m = w.model();
  mjData* d = mj_makeData(m);
  const double handZ = vm["hand-z"].as<double>() / 1000, minPitch = vm["min-pitch"].as<double>(),
               maxPitch = vm["max-pitch"].as<double>();
  constexpr std::size_t vars[] = {J::LShoulderPitch, J::LShoulderRoll, J::LElbowRoll, J::LHipYawPitch, J::LHipRoll,
                                  J::LHipPitch, J::LKneePitch, J::LAnklePitch, J::LAnkleRoll};
  auto fix = [](Keyframe& f) {
    for (std::size_t j = 0; j < J::NUM; ++j) f.angles[j] = std::clamp(f.angles[j], J::limits[j].min, J::limits[j].max);
  };
  StaticPose best = staticPose(m, d, k.angles);
  double bestCost = squatCost(best, handZ, minPitch, maxPitch);
  std::mt19937 rng(vm["search-seed"].as<unsigned>());
  std::normal_distribution<float> n(0, 1);
  float sigma = units::deg2rad(10);
  for (int it = 0; it < vm["iters"].as<int>(); ++it) {
    Keyframe c = k;
    for (std::size_t v : vars)
      if (rng() % 3 == 0) c.angles[v] += sigma * n(rng);
    // HYP is one motor for both legs; the rest mirror.
    mirror(c);
    fix(c);
    const StaticPose p = staticPose(m, d, c.angles);
    const double cost = squatCost(p, handZ, minPitch, maxPitch);
    if (cost < bestCost) bestCost = cost, best = p, k = c;
    if (it % 2000 == 1999) sigma = std::max(units::deg2rad(1), sigma * 0.7f);
  }
  mj_deleteData(d);
  std::printf("best (cost %.4f):\n  ", bestCost);
  std::vector<Keyframe> one{k};
  std::printf("%s", scriptText(one).c_str());
  std::printf("  torso %.0f mm, pitch %.0f deg; soles tilted %.1f deg; CoM %+.0f mm inside the soles' hull, %.0f mm high;"
              " shoulders %.0f mm; hand %.0f mm high, %.0f mm ahead of the CoM; knees %.0f mm apart\n",
              best.torsoZ * 1000, best.pitchDeg, best.rightSoleTiltDeg, best.comMargin * 1000, best.comZ * 1000,
              best.shoulderZ * 1000, best.handZ * 1000, best.handAhead * 1000, best.kneeGap * 1000);
  return 0;
}

// ---- play: per-keyframe diagnostics ----

// The simulator of the trials (issue 16): --sim.profile, --robot-seed, every simulator key.
TrialOptions simulatorOf(const po::variables_map& vm) {
  RigOptions rig;
  readRigOptions(vm, rig);
  TrialOptions o;
  o.config = rig.config;
  o.robotSeed = rig.robotSeed;
  return o;
}

int play(const po::variables_map& vm) {
  const bool front = vm["side"].as<std::string>() == "front";
  const std::string posDir = defaultPosDir();
  GetupScripts scripts;
  scripts.front = loadPosFile(vm.count("pos") && front ? vm["pos"].as<std::string>() : posDir + "/getupFront.pos");
  scripts.back = loadPosFile(vm.count("pos") && !front ? vm["pos"].as<std::string>() : posDir + "/getupBack.pos");
  const std::vector<TrialCondition> conditions =
      scenarioConditions(vm["seed"].as<unsigned>(), vm["tries"].as<int>(), front, vm.count("sideways") > 0);
  int ok = 0;
  for (std::size_t i = 0; i < conditions.size(); ++i) {
    std::printf("try %zu: push (%.2f, %.2f) N s\n", i + 1, conditions[i].pushX, conditions[i].pushY);
    TrialOptions o = simulatorOf(vm);
    o.timeout = vm["timeout"].as<double>();
    o.verbose = true;
    const TrialResult r = runGetupTrial(scripts, conditions[i], o);
    std::printf("  => %s (landed %s, %d get-ups started, score %.2f)\n",
                r.stood ? ("stood at " + std::to_string(r.tUp).substr(0, 4) + " s").c_str() : "did not stand",
                r.landed == 1 ? "front" : r.landed == -1 ? "back" : "side", r.getups, r.score);
    ok += r.stood;
  }
  std::printf("%d/%zu stood\n", ok, conditions.size());
  return 0;
}

// ---- search: random coordinate search ----

// The parameters of one keyframe the search varies: the head pitch, the left side (the right
// mirrors it) and the duration.
constexpr std::size_t kLeft[] = {J::HeadPitch, J::LShoulderPitch, J::LShoulderRoll, J::LElbowYaw, J::LElbowRoll,
                                 J::LHipYawPitch, J::LHipRoll, J::LHipPitch, J::LKneePitch, J::LAnklePitch,
                                 J::LAnkleRoll};

// With --asym the right side is varied on its own (a roll is not symmetric).
constexpr std::size_t kRight[] = {J::RShoulderPitch, J::RShoulderRoll, J::RElbowYaw, J::RElbowRoll, J::RHipRoll,
                                  J::RHipPitch, J::RKneePitch, J::RAnklePitch, J::RAnkleRoll, J::HeadYaw};

void mirror(Keyframe& k) {
  k.angles[J::RShoulderPitch] = k.angles[J::LShoulderPitch];
  k.angles[J::RShoulderRoll] = -k.angles[J::LShoulderRoll];
  k.angles[J::RElbowYaw] = -k.angles[J::LElbowYaw];
  k.angles[J::RElbowRoll] = -k.angles[J::LElbowRoll];
  k.angles[J::RHipRoll] = -k.angles[J::LHipRoll];
  k.angles[J::RHipPitch] = k.angles[J::LHipPitch];
  k.angles[J::RKneePitch] = k.angles[J::LKneePitch];
  k.angles[J::RAnklePitch] = k.angles[J::LAnklePitch];
  k.angles[J::RAnkleRoll] = -k.angles[J::LAnkleRoll];
}

void clampToLimits(Keyframe& k) {
  for (std::size_t j = 0; j < J::NUM; ++j)
    k.angles[j] = std::clamp(k.angles[j], J::limits[j].min, J::limits[j].max);
  k.durationMs = std::clamp(std::round(k.durationMs / 10) * 10, 50.0f, 3000.0f);
  k.holdMs = std::clamp(std::round(k.holdMs / 10) * 10, 0.0f, 3000.0f);
}

// The mean score over the pushes, on each of `robots` (variation seeds; empty: base's robot).
double evaluate(const GetupScripts& s, const std::vector<TrialCondition>& cs, bool front, double timeout,
                int* stoodOut, const TrialOptions& base, const std::vector<unsigned>& robots) {
  double score = 0;
  int stood = 0, n = 0;
  const std::vector<unsigned> seeds = robots.empty() ? std::vector<unsigned>{base.robotSeed} : robots;
  for (const unsigned seed : seeds)
    for (const TrialCondition& c : cs) {
      TrialOptions o = base;
      o.robotSeed = seed;
      o.timeout = timeout;
      o.onlySide = front ? 1 : -1;
      const TrialResult r = runGetupTrial(s, c, o);
      score += r.score;
      stood += r.stood;
      ++n;
    }
  if (stoodOut) *stoodOut = stood;
  return score / n;
}

// --robots "2,3,5": the variation seeds a search scores each candidate on (issue 16).
std::vector<unsigned> robotSeedsOf(const po::variables_map& vm) {
  std::vector<unsigned> out;
  if (!vm.count("robots")) return out;
  std::stringstream in(vm["robots"].as<std::string>());
  std::string item;
  while (std::getline(in, item, ',')) {
    char* end = nullptr;
    const unsigned long v = std::strtoul(item.c_str(), &end, 10);
    if (item.empty() || *end != '\0' || v > 1000000)
      throw std::runtime_error("--robots '" + vm["robots"].as<std::string>() + "': expected variation seeds like 2,3,5");
    out.push_back(static_cast<unsigned>(v));
  }
  return out;
}

int search(const po::variables_map& vm) {
  const bool front = vm["side"].as<std::string>() == "front";
  const std::string posDir = defaultPosDir();
  GetupScripts best;
  best.front = loadPosFile(front ? vm["pos"].as<std::string>() : posDir + "/getupFront.pos");
  best.back = loadPosFile(!front ? vm["pos"].as<std::string>() : posDir + "/getupBack.pos");
  std::vector<Keyframe>& script = front ? best.front : best.back;
  const std::size_t from = static_cast<std::size_t>(std::max(1, vm["from"].as<int>()) - 1);
  const std::size_t to = std::min(script.size(), static_cast<std::size_t>(vm["to"].as<int>()));
  const std::string out = vm["out"].as<std::string>();
  const double sigma = units::deg2rad(vm["sigma"].as<double>());
  const double timeout = vm["timeout"].as<double>();
  const bool asym = vm.count("asym") > 0;
  const bool holds = vm.count("holds") > 0;
  const std::vector<TrialCondition> cs = scenarioConditions(vm["seed"].as<unsigned>(), vm["tries"].as<int>(), front);
  std::mt19937 rng(vm["search-seed"].as<unsigned>());
  std::normal_distribution<float> n(0, 1);
  int bestStood = 0;
  const std::vector<unsigned> robots = robotSeedsOf(vm);
  const std::size_t trials = cs.size() * std::max<std::size_t>(1, robots.size());
  double bestScore = evaluate(best, cs, front, timeout, &bestStood, simulatorOf(vm), robots);
  std::printf("start: score %.3f, %d/%zu stood\n", bestScore, bestStood, trials);
  std::fflush(stdout);
  const int iters = vm["iters"].as<int>();
  for (int it = 0; it < iters; ++it) {
    GetupScripts cand = best;
    std::vector<Keyframe>& cs_ = front ? cand.front : cand.back;
    // Change a few coordinates: one keyframe, 1-3 of its parameters.
    std::uniform_int_distribution<std::size_t> pickFrame(from, to - 1);
    const int changes = 1 + static_cast<int>(rng() % 3);
    const std::size_t f = pickFrame(rng);
    const std::size_t nl = std::size(kLeft), nr = asym ? std::size(kRight) : 0;
    for (int c = 0; c < changes; ++c) {
      const std::size_t p = rng() % (nl + nr + 1);
      if (p == nl + nr) {
        if (holds && rng() % 2)  // issue 16: the hold until the joints arrive
          cs_[f].holdMs = std::max(0.0f, cs_[f].holdMs + 200.0f * n(rng));
        else
          cs_[f].durationMs *= std::exp(0.3f * n(rng));
      } else if (p >= nl) {
        cs_[f].angles[kRight[p - nl]] += static_cast<float>(sigma) * n(rng);
      } else {
        cs_[f].angles[kLeft[p]] += static_cast<float>(sigma) * n(rng);
      }
    }
    if (!asym) mirror(cs_[f]);
    clampToLimits(cs_[f]);
    int stood = 0;
    const double score = evaluate(cand, cs, front, timeout, &stood, simulatorOf(vm), robots);
    if (score > bestScore) {
      bestScore = score;
      bestStood = stood;
      best = cand;
      std::ofstream(out) << scriptText(script);
      std::printf("iter %d: keyframe %zu -> score %.3f, %d/%zu stood (written to %s)\n", it + 1, f + 1, score, stood,
                  trials, out.c_str());
      std::fflush(stdout);
    }
  }
  std::printf("best: score %.3f, %d/%zu stood\n", bestScore, bestStood, trials);
  std::ofstream(out) << scriptText(script);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  po::options_description opts("getup_tool pose|play|search [options]");
  opts.add_options()("help,h", "this help")("command", po::value<std::string>(), "pose, play or search")(
      "side", po::value<std::string>()->default_value("front"), "front or back")(
      "pos", po::value<std::string>(), ".pos script to use for --side (default: config/pos's)")(
      "line", po::value<int>()->default_value(1), "pose: the keyframe (1-based)")(
      "angles", po::value<std::string>(), "pose: the 21 angles in degrees instead of --pos/--line")(
      "tries", po::value<int>()->default_value(4), "pushes per evaluation")(
      "seed", po::value<unsigned>()->default_value(1), "the scenario's seed (motion_scenarios --seed)")(
      "timeout", po::value<double>()->default_value(20), "s after the push")(
      "out", po::value<std::string>()->default_value("/tmp/getup_best.pos"), "search: best script")(
      "from", po::value<int>()->default_value(1), "search: first keyframe varied (1-based)")(
      "to", po::value<int>()->default_value(1000), "search: last keyframe varied (1-based)")(
      "iters", po::value<int>()->default_value(300), "search: candidates")(
      "sigma", po::value<double>()->default_value(8), "search: deg, size of a change")(
      "search-seed", po::value<unsigned>()->default_value(7), "search: its random seed")(
      "asym", "search: vary the right side on its own (no mirroring)")(
      "sideways", "play: push the robot over sideways (front: to its left, back: to its right)")(
      "robots", po::value<std::string>(), "search: score on these variation seeds, e.g. 2,3,5 (issue 16)")(
      "holds", "search: vary the keyframes' holds too (wait until the joints arrive, issue 16)")(
      "hand-z", po::value<double>()->default_value(0), "squat: mm, the hands at most this high")(
      "min-pitch", po::value<double>()->default_value(0), "squat: deg, the torso pitched at least this")(
      "max-pitch", po::value<double>()->default_value(90), "squat: deg, the torso pitched at most this");
  addRigOptions(opts);  // play and search: the simulator's profile, robot seed and keys (issue 16)
  po::positional_options_description pos;
  pos.add("command", 1);
  po::variables_map vm;
  try {
    po::store(po::command_line_parser(argc, argv).options(opts).positional(pos).run(), vm);
    readWalkConfigFile(opts, vm);  // --walk-config, as motion_scenarios and variation_bench read it
    po::notify(vm);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "getup_tool: %s\n", e.what());
    return 2;
  }
  if (vm.count("help") || !vm.count("command")) {
    std::cout << opts << '\n';
    return vm.count("help") ? 0 : 2;
  }
  const std::string side = vm["side"].as<std::string>();
  if (side != "front" && side != "back") {
    std::fprintf(stderr, "getup_tool: --side '%s': must be front or back\n", side.c_str());
    return 2;
  }
  rslog::setLevel(rslog::Level::ERROR);
  try {
    const std::string c = vm["command"].as<std::string>();
    if (c == "pose") return pose(vm);
    if (c == "squat") return squat(vm);
    if (c == "arm") return arm(vm);
    if (c == "play") return play(vm);
    if (c == "search") {
      if (!vm.count("pos")) {
        std::fprintf(stderr, "getup_tool search: --pos FILE is required\n");
        return 2;
      }
      return search(vm);
    }
    std::fprintf(stderr, "getup_tool: unknown command '%s' (pose, play or search)\n", c.c_str());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "getup_tool: %s\n", e.what());
    return 1;
  }
}
