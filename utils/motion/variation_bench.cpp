// variation_bench (issue 16): the motions over a population of simulated robots, each with its
// own variation seed (mass +-5 %, motor strength +-10 %, sole friction 0.5-1.0, sensor
// biases), under the ideal and the realistic simulator profiles. Prints each robot's figures
// and, per profile, their distribution over the robots (median and worst):
//   - FastWalk forward at its full step (walk.fast.maxforward): the speed sustained over the
//     last 4 m of 5 m, and whether it fell;
//   - FastWalk under random omni-directional commands (held 1-3 s) for --random-seconds: falls;
//   - get-ups: --getup-tries pushes onto the front and onto the back (GetupTrial, as
//     `motion_scenarios getup`): how many stood up for good within 20 s;
//   - kicks at full power, ball within +-15 mm of its spot, --kick-tries times each (KickTrial,
//     as `motion_scenarios kick`): each of --kick-kinds (forward, side, backward) asked for each
//     of --kick-actions (kick: KICK, the kick generator; slow: SLOW with power, SlowWalk's kick,
//     §6.10; backward is always SLOW), with --kick-foot: falls and the distances, per robot and
//     pooled over the robots (issue 16: "distances reported as distributions").
//   - odometry (OdometryTrial, as `motion_scenarios odometry`): the error per metre walked and
//     per 100 deg turned, and the true / walked slips, whose median over the robots is a
//     calibration of walk.fast.slip* (issue 16: calibrate on some robots, judge on others:
//     `--first-seed 1 --robots 5`, then `--first-seed 6 --robots 5 --walk.fast.slip... `).
//
//   variation_bench [--robots 10] [--profiles ideal,realistic] [--what walk,random,getup,kick,odometry]
//                   [--getup-tries 5] [--getup-sides front,back] [--getup-sideways] [--kick-tries 5] [--random-seconds 60] [--random-head-sweep 0]
//                   [--kick-kinds forward,side,backward] [--kick-actions kick,slow] [--kick-foot right|left]
// Every simulator key (--latency.command_ms 40, ...) and walk option is taken over each profile.
#include <boost/program_options.hpp>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "GetupTrial.hpp"
#include "KickTrial.hpp"
#include "OdometryTrial.hpp"
#include "SimRig.hpp"
#include "WorldSetup.hpp"
#include "motion/generator/Poses.hpp"
#include "utils/options.hpp"

namespace po = boost::program_options;
using namespace motiontools;
using Body = ActionCommand::Body;

namespace {

struct RobotFigures {
  unsigned seed = 0;
  double mass = 0, friction = 0, minStrength = 0, maxStrength = 0;
  double speed = NAN;  // cm/s, NAN: not measured (fell before)
  bool walkFell = false;
  int randomFalls = -1;
  int frontUp = -1, backUp = -1;
  std::vector<std::vector<KickResult>> kicks;  // per kick spec
  OdometryResult odometry;
};

double median(std::vector<double> v) {
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : (v[n / 2 - 1] + v[n / 2]) / 2;
}

// The q-quantile (0..1) by linear interpolation between the sorted values.
double quantile(std::vector<double> v, double q) {
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  const double at = q * static_cast<double>(v.size() - 1);
  const std::size_t i = static_cast<std::size_t>(at);
  return i + 1 < v.size() ? v[i] + (v[i + 1] - v[i]) * (at - static_cast<double>(i)) : v.back();
}

// FastWalk forward over 5 m from the own half, speed measured once it is 1 m in.
void forwardWalk(RigOptions o, RobotFigures& out) {
  o.x = -2600;
  SimRig rig(o);
  rig.run(bodyRequest(Body::STAND), 1.0);
  const sim::ObjectTruth start = rig.truth();
  double tMeasure = -1, xMeasure = 0;
  bool fell = false;
  rig.run(bodyRequest(Body::FAST, o.walk.fast.maxForwardMm), 60, [&] {
    const sim::ObjectTruth t = rig.truth();
    if (tMeasure < 0 && t.x - start.x > 1000) tMeasure = rig.seconds(), xMeasure = t.x;
    fell = t.fallen;
    return fell || t.x - start.x >= 5000;
  });
  out.walkFell = fell;
  if (!fell && tMeasure > 0 && rig.seconds() > tMeasure + 1)
    out.speed = (rig.truth().x - xMeasure) / (rig.seconds() - tMeasure) / 10;
}

// Random omni-directional FastWalk commands (as `motion_scenarios random`): falls.
// headSweep > 0: the head sweeps +-headSweep rad of yaw every 6 s at 0.4 of its speed, 0.15 rad
// down, as behaviours/roles/tour.py's scan does while it walks (the head is 476 g of the robot's
// 5 kg: the localisation tours fell where the random walk with a still head did not; with the
// sweep it did not either, utils/motion/README.md, so the head was not the tours' cause).
int randomWalk(RigOptions o, double seconds, double headSweep) {
  o.x = 0;
  SimRig rig(o);
  rig.run(bodyRequest(Body::STAND), 1.0);
  std::mt19937 rng(o.seed);
  std::uniform_real_distribution<double> u(-1, 1), hold(1, 3), p(0, 1);
  const walk::FastWalkConfig& w = o.walk.fast;
  int falls = 0;
  const double end = rig.seconds() + seconds;
  while (rig.seconds() < end) {
    const sim::ObjectTruth now = rig.truth();
    double f = 0, l = 0, t = 0;
    const double r = std::hypot(now.x, now.y);
    if (r > 1800) {
      const double err = std::remainder(std::atan2(-now.y, -now.x) - now.heading, 2 * M_PI);
      t = std::clamp(err, -1.0, 1.0) * w.maxTurnRad;
      f = std::abs(err) < 0.6 ? w.maxForwardMm : 0;
    } else if (p(rng) >= 0.1) {
      f = u(rng) > 0 ? std::abs(u(rng)) * w.maxForwardMm : -std::abs(u(rng)) * w.maxBackwardMm;
      l = u(rng) * w.maxLeftMm;
      t = u(rng) * w.maxTurnRad;
    }
    bool fell = false;
    ActionCommand::All request = bodyRequest(Body::FAST, f, l, t);
    // In 10 ms cycles; with the sweep, a new head target every 3 (Perception's 30 Hz).
    long cycles = std::lround((r > 1800 ? 1.0 : hold(rng)) * 100);
    while (!fell && cycles > 0) {
      const long n = headSweep > 0 ? std::min(cycles, 3L) : cycles;
      if (headSweep > 0) {
        request.head.yaw = static_cast<float>(headSweep * std::sin(2 * M_PI * rig.seconds() / 6.0));
        request.head.pitch = 0.15f;
        request.head.yawSpeed = 0.4f;
      }
      rig.run(request, static_cast<double>(n) / 100, [&] { return fell = rig.fallen(); });
      cycles -= n;
    }
    if (fell) {
      ++falls;
      const sim::ObjectTruth n = rig.truth();
      JointValues stand;
      stand.angles = poses::stand();
      stand.stiffnesses.fill(1);
      rig.world().placeRobot(0, n.x, n.y, n.heading, stand);
      rig.tree().reset();
      rig.run(bodyRequest(Body::STAND), 1.0);
    }
  }
  return falls;
}

// --kick-tries kicks of one spec; the sensor noise and ball placement from the bench's seed.
std::vector<KickResult> kicks(const RigOptions& o, const KickSpec& k, int tries) {
  std::mt19937 rng(o.seed);
  std::vector<KickResult> out;
  for (int i = 0; i < tries; ++i) out.push_back(runKickTrial(o, k, rng));
  return out;
}

int falls(const std::vector<KickResult>& v) {
  return static_cast<int>(std::count_if(v.begin(), v.end(), [](const KickResult& r) { return r.fell; }));
}
std::vector<double> metres(const std::vector<KickResult>& v) {
  std::vector<double> m;
  for (const KickResult& r : v) m.push_back(r.distanceMm / 1000);
  return m;
}

std::vector<std::string> split(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream in(s);
  for (std::string item; std::getline(in, item, ',');)
    if (!item.empty()) out.push_back(item);
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  po::options_description desc("variation_bench [options]");
  desc.add_options()("help,h", "print the options and exit")(
      "robots", po::value<int>()->default_value(10), "robots: variation seeds first-seed .. first-seed + robots - 1")(
      "first-seed", po::value<unsigned>()->default_value(1), "the first robot's variation seed")(
      "profiles", po::value<std::string>()->default_value("ideal,realistic"), "simulator profiles, comma-separated")(
      "what", po::value<std::string>()->default_value("walk,random,getup,kick"), "the measurements, comma-separated")(
      "getup-tries", po::value<int>()->default_value(5), "pushes per side per robot")(
      "getup-sides", po::value<std::string>()->default_value("front,back"), "get-up: the sides pushed onto, comma-separated")(
      "getup-sideways", "get-up: the pushes turned 90 degrees, onto a side (front: left, back: right; the fall guard rolls it over)")(
      "kick-tries", po::value<int>()->default_value(5), "kicks per robot, of each kind and action")(
      "kick-kinds", po::value<std::string>()->default_value("forward"), "kicks: forward, side, backward, comma-separated")(
      "kick-actions", po::value<std::string>()->default_value("kick"),
      "kicks asked for as KICK (kick) and/or as SLOW with power (slow, SlowWalk's kick), comma-separated")(
      "kick-foot", po::value<std::string>()->default_value("right"), "the kicking foot, right or left")(
      "random-seconds", po::value<double>()->default_value(60), "s of random omni-directional walking per robot")(
      "random-head-sweep", po::value<double>()->default_value(0), "rad: the head sweeps +-this yaw every 6 s while walking at random (tour.py's scan: 1.6)")(
      "seed", po::value<unsigned>()->default_value(1), "sensor-noise, push, ball-placement and command seed");
  walk::addWalkOptions(desc);
  addRigOptions(desc);
  po::variables_map vm;
  if (const auto exit = options::parseToolCommandLine("variation_bench", argc, argv, desc, vm)) return *exit;
  try {
    readWalkConfigFile(desc, vm);
    const int robots = vm["robots"].as<int>();
    if (robots < 1) throw std::invalid_argument("--robots must be >= 1");
    const std::vector<std::string> profiles = split(vm["profiles"].as<std::string>());
    const std::vector<std::string> what = split(vm["what"].as<std::string>());
    for (const std::string& w : what)
      if (w != "walk" && w != "random" && w != "getup" && w != "kick" && w != "odometry")
        throw std::invalid_argument("--what: '" + w + "' is not one of walk, random, getup, kick, odometry");
    auto wants = [&](const char* w) { return std::find(what.begin(), what.end(), w) != what.end(); };
    const int getupTries = vm["getup-tries"].as<int>(), kickTries = vm["kick-tries"].as<int>();
    if (getupTries < 1 || kickTries < 1) throw std::invalid_argument("--getup-tries and --kick-tries must be at least 1");
    const std::vector<std::string> sides = split(vm["getup-sides"].as<std::string>());
    for (const std::string& s : sides)
      if (s != "front" && s != "back") throw std::invalid_argument("--getup-sides: '" + s + "' is not front or back");
    auto wantsSide = [&](bool front) { return std::find(sides.begin(), sides.end(), front ? "front" : "back") != sides.end(); };
    // The kicks: every kind asked for every way (the backward kick only as SLOW, once).
    std::vector<KickSpec> kickSpecs;
    const std::string foot = vm["kick-foot"].as<std::string>();
    if (foot != "right" && foot != "left") throw std::invalid_argument("--kick-foot '" + foot + "': must be right or left");
    const std::vector<std::string> actions = split(vm["kick-actions"].as<std::string>());
    if (actions.empty()) throw std::invalid_argument("--kick-actions: give kick and/or slow");
    for (const std::string& kind : split(vm["kick-kinds"].as<std::string>())) {
      bool backDone = false;
      for (const std::string& action : actions) {
        KickSpec k;
        k.kind = kickKind(kind, "--kick-kinds:");
        k.asSlow = kickAsSlow(action, "--kick-actions:");
        k.rightFoot = foot == "right";
        if (k.kind == KickSpec::Kind::Backward) {
          if (backDone) continue;
          k.asSlow = backDone = true;
        }
        kickSpecs.push_back(k);
      }
    }
    if (wants("kick") && kickSpecs.empty()) throw std::invalid_argument("--kick-kinds: give forward, side and/or backward");
    const double randomSeconds = vm["random-seconds"].as<double>();
    const unsigned seed = vm["seed"].as<unsigned>();
    const GetupScripts scripts = loadGetupScripts(defaultPosDir());
    const std::string file = vm.count("sim-config") ? vm["sim-config"].as<std::string>() : sim::defaultConfigPath();
    for (const std::string& profile : profiles) {
      sim::SimConfig base = sim::loadSimulatorConfig(file);
      sim::applyProfile(base, profile);
      base = sim::simulatorConfig(vm, base);  // the keys given on the command line over it
      std::printf("profile %s (latency: command %d ms, sensor %d ms; torque-speed %s; encoders %d bits; IMU filter %s)\n",
                  profile.c_str(), base.latency.commandMs, base.latency.sensorMs, base.motor.torqueSpeed ? "on" : "off",
                  base.sensors.jointEncoderBits, base.sensors.angleFromFilter ? "on" : "off");
      std::vector<RobotFigures> all;
      for (int k = 0; k < robots; ++k) {
        RobotFigures f;
        f.seed = vm["first-seed"].as<unsigned>() + static_cast<unsigned>(k);
        RigOptions o;
        o.config = base;
        o.robotSeed = f.seed;
        o.seed = seed;
        o.walk = walk::walkConfig(vm);
        {
          SimRig probe(o);
          const sim::RobotVariation& v = probe.world().variation(0);
          f.mass = probe.world().robotMass(0);
          f.friction = v.footFriction;
          f.minStrength = *std::min_element(v.strength.begin(), v.strength.end());
          f.maxStrength = *std::max_element(v.strength.begin(), v.strength.end());
        }
        if (wants("walk")) forwardWalk(o, f);
        if (wants("random")) f.randomFalls = randomWalk(o, randomSeconds, vm["random-head-sweep"].as<double>());
        if (wants("getup")) {
          TrialOptions t;
          t.config = rigConfig(o);
          t.robotSeed = f.seed;
          f.frontUp = f.backUp = 0;
          for (const bool front : {true, false}) {
            if (!wantsSide(front)) continue;  // its count stays 0 and is not printed
            for (const TrialCondition& c : scenarioConditions(seed, getupTries, front, vm.count("getup-sideways") > 0))
              (front ? f.frontUp : f.backUp) += runGetupTrial(scripts, c, t).stood;
          }
        }
        if (wants("kick"))
          for (const KickSpec& spec : kickSpecs) f.kicks.push_back(kicks(o, spec, kickTries));
        if (wants("odometry")) f.odometry = runOdometryLegs(o);
        std::printf("  robot %2u: mass %.3f kg, sole friction %.2f, strength %.2f-%.2f |", f.seed, f.mass, f.friction,
                    f.minStrength, f.maxStrength);
        if (wants("walk")) std::printf(" forward %s %.1f cm/s |", f.walkFell ? "FELL" : "", f.speed);
        if (wants("random")) std::printf(" random %.0f s: %d fall(s) |", randomSeconds, f.randomFalls);
        if (wants("getup") && wantsSide(true)) std::printf(" get-up front %d/%d |", f.frontUp, getupTries);
        if (wants("getup") && wantsSide(false)) std::printf(" get-up back %d/%d |", f.backUp, getupTries);
        if (wants("kick"))
          for (std::size_t i = 0; i < kickSpecs.size(); ++i) {
            const std::vector<double> m = metres(f.kicks[i]);
            std::printf(" kick %s %d/%d fell, median %.2f m (%.2f-%.2f) |", kickName(kickSpecs[i]).c_str(),
                        falls(f.kicks[i]), kickTries, median(m), *std::min_element(m.begin(), m.end()),
                        *std::max_element(m.begin(), m.end()));
          }
        if (wants("odometry"))
          std::printf(" odometry %.1f mm/m, %.1f deg/100 deg%s; slip true/walked forward %.3f, backward %.3f, left "
                      "%.3f, turn on the spot %.3f, turn walking %.3f |",
                      f.odometry.errorPerMetre(), f.odometry.headingPer100(), f.odometry.fell ? " FELL" : "",
                      f.odometry.slipForward, f.odometry.slipBackward, f.odometry.slipLeft, f.odometry.slipTurnSpot,
                      f.odometry.slipTurnWalking);
        std::printf("\n");
        std::fflush(stdout);
        all.push_back(f);
      }
      std::printf("%s, %d robots (median, worst):\n", profile.c_str(), robots);
      auto column = [&](auto get) {
        std::vector<double> v;
        for (const RobotFigures& f : all) v.push_back(get(f));
        return v;
      };
      if (wants("walk")) {
        std::vector<double> speeds;
        int fell = 0;
        for (const RobotFigures& f : all) {
          fell += f.walkFell;
          if (!f.walkFell && std::isfinite(f.speed)) speeds.push_back(f.speed);
        }
        std::printf("  FastWalk forward: %d/%d robots fell; speed of the others median %.1f cm/s, worst %.1f cm/s\n", fell,
                    robots, median(speeds), speeds.empty() ? NAN : *std::min_element(speeds.begin(), speeds.end()));
      }
      if (wants("random")) {
        const std::vector<double> v = column([](const RobotFigures& f) { return f.randomFalls; });
        std::printf("  random walk %.0f s: falls per robot median %.1f, worst %.0f; robots with no fall %ld/%d\n",
                    randomSeconds, median(v), *std::max_element(v.begin(), v.end()),
                    std::count(v.begin(), v.end(), 0.0), robots);
      }
      if (wants("getup")) {
        const std::vector<double> fr = column([](const RobotFigures& f) { return f.frontUp; });
        const std::vector<double> bk = column([](const RobotFigures& f) { return f.backUp; });
        if (wantsSide(true))
          std::printf("  get-up front: median %.1f/%d, worst %.0f/%d\n", median(fr), getupTries,
                      *std::min_element(fr.begin(), fr.end()), getupTries);
        if (wantsSide(false))
          std::printf("  get-up back: median %.1f/%d, worst %.0f/%d\n", median(bk), getupTries,
                      *std::min_element(bk.begin(), bk.end()), getupTries);
      }
      if (wants("kick"))
        for (std::size_t i = 0; i < kickSpecs.size(); ++i) {
          std::vector<double> kf, kd, pooled;
          for (const RobotFigures& f : all) {
            const std::vector<double> m = metres(f.kicks[i]);
            kf.push_back(falls(f.kicks[i]));
            kd.push_back(median(m));
            pooled.insert(pooled.end(), m.begin(), m.end());
          }
          std::printf("  %s kick: falls per robot median %.1f/%d, worst %.0f/%d, robots with no fall %ld/%d; distance "
                      "(per-robot medians) median %.2f m, worst %.2f m; all %zu kicks: min %.2f, p10 %.2f, median "
                      "%.2f, p90 %.2f, max %.2f m\n",
                      kickName(kickSpecs[i]).c_str(), median(kf), kickTries, *std::max_element(kf.begin(), kf.end()),
                      kickTries, std::count(kf.begin(), kf.end(), 0.0), robots, median(kd),
                      *std::min_element(kd.begin(), kd.end()), pooled.size(), quantile(pooled, 0),
                      quantile(pooled, 0.1), quantile(pooled, 0.5), quantile(pooled, 0.9), quantile(pooled, 1));
        }
      if (wants("odometry")) {
        const std::vector<double> pm = column([](const RobotFigures& f) { return f.odometry.errorPerMetre(); });
        const std::vector<double> ph = column([](const RobotFigures& f) { return f.odometry.headingPer100(); });
        const long fell = std::count_if(all.begin(), all.end(), [](const RobotFigures& f) { return f.odometry.fell; });
        const walk::FastWalkConfig w = walk::walkConfig(vm).fast;
        std::printf("  odometry (slips forward %.3f, backward %.3f, left %.3f, turn %.3f, on the spot %.3f): position "
                    "error per metre median %.1f mm, worst %.1f mm; heading error per 100 deg median %.1f deg, worst "
                    "%.1f deg; robots that fell %ld/%d\n",
                    w.slipForward, w.forwardSlip(-1), w.slipLeft, w.slipTurn, w.turnSlip(0), median(pm), *std::max_element(pm.begin(), pm.end()),
                    median(ph), *std::max_element(ph.begin(), ph.end()), fell, robots);
        auto med = [&](double OdometryResult::*m) {
          return median(column([m](const RobotFigures& f) { return f.odometry.*m; }));
        };
        std::printf("  odometry calibration (median true/walked over these robots): --walk.fast.slipforward %.3f "
                    "--walk.fast.slipbackward %.3f --walk.fast.slipleft %.3f --walk.fast.slipturn %.3f "
                    "--walk.fast.slipturnspot %.3f\n",
                    med(&OdometryResult::slipForward), med(&OdometryResult::slipBackward),
                    med(&OdometryResult::slipLeft), med(&OdometryResult::slipTurnWalking),
                    med(&OdometryResult::slipTurnSpot));
      }
      std::fflush(stdout);
    }
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "variation_bench: " << e.what() << '\n';
    return 2;
  }
}
