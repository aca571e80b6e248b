// variation_bench (issue 16): the motions over a population of simulated robots, each with its
// own variation seed (mass +-5 %, motor strength +-10 %, sole friction 0.5-1.0, sensor
// biases), under the ideal and the realistic simulator profiles. Prints each robot's figures
// and, per profile, their distribution over the robots (median and worst):
//   - FastWalk forward at its full step (walk.fast.maxforward): the speed sustained over the
//     last 4 m of 5 m, and whether it fell;
//   - FastWalk under random omni-directional commands (held 1-3 s) for --random-seconds: falls;
//   - get-ups: --getup-tries pushes onto the front and onto the back (GetupTrial, as
//     `motion_scenarios getup`): how many stood up for good within 20 s;
//   - the forward kick, full power, right foot, ball within +-15 mm of its spot, --kick-tries
//     times: falls and the distance.
//
//   variation_bench [--robots 10] [--profiles ideal,realistic] [--what walk,random,getup,kick]
//                   [--getup-tries 5] [--getup-sides front,back] [--kick-tries 5] [--random-seconds 60]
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
#include "SimRig.hpp"
#include "WorldSetup.hpp"
#include "motion/generator/Poses.hpp"
#include "motion/walk/KickGenerator.hpp"
#include "utils/options.hpp"

namespace po = boost::program_options;
using namespace motiontools;
using Body = ActionCommand::Body;

namespace {

ActionCommand::All request(Body::ActionType a, double f = 0, double l = 0, double t = 0, double power = 1) {
  ActionCommand::All r;
  r.body.actionType = a;
  r.body.forward = static_cast<std::int32_t>(std::lround(f));
  r.body.left = static_cast<std::int32_t>(std::lround(l));
  r.body.turn = static_cast<float>(t);
  r.body.power = static_cast<float>(power);
  return r;
}

struct RobotFigures {
  unsigned seed = 0;
  double mass = 0, friction = 0, minStrength = 0, maxStrength = 0;
  double speed = NAN;  // cm/s, NAN: not measured (fell before)
  bool walkFell = false;
  int randomFalls = -1;
  int frontUp = -1, backUp = -1;
  int kickFalls = -1;
  double kickMedian = NAN;  // m
};

double median(std::vector<double> v) {
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : (v[n / 2 - 1] + v[n / 2]) / 2;
}

// FastWalk forward over 5 m from the own half, speed measured once it is 1 m in.
void forwardWalk(RigOptions o, RobotFigures& out) {
  o.x = -2600;
  SimRig rig(o);
  rig.run(request(Body::STAND), 1.0);
  const sim::ObjectTruth start = rig.truth();
  double tMeasure = -1, xMeasure = 0;
  bool fell = false;
  rig.run(request(Body::FAST, o.walk.fast.maxForwardMm), 60, [&] {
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
int randomWalk(RigOptions o, double seconds) {
  o.x = 0;
  SimRig rig(o);
  rig.run(request(Body::STAND), 1.0);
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
    rig.run(request(Body::FAST, f, l, t), r > 1800 ? 1.0 : hold(rng), [&] { return fell = rig.fallen(); });
    if (fell) {
      ++falls;
      const sim::ObjectTruth n = rig.truth();
      JointValues stand;
      stand.angles = poses::stand();
      stand.stiffnesses.fill(1);
      rig.world().placeRobot(0, n.x, n.y, n.heading, stand);
      rig.tree().reset();
      rig.run(request(Body::STAND), 1.0);
    }
  }
  return falls;
}

// Forward kicks, right foot, full power (as `motion_scenarios kick`).
void kicks(RigOptions o, int tries, RobotFigures& out) {
  const std::array<double, 2> spot = walk::KickGenerator::ballSpot(walk::KickGenerator::Kind::ForwardRight);
  std::mt19937 rng(o.seed);
  std::uniform_real_distribution<double> u(-15, 15);
  o.x = -2000;
  std::vector<double> dist;
  int falls = 0;
  for (int i = 0; i < tries; ++i) {
    o.seed = static_cast<unsigned>(rng());
    SimRig rig(o);
    rig.run(request(Body::STAND), 1.0);
    const sim::ObjectTruth r = rig.truth();
    const double bx = spot[0] + u(rng), by = spot[1] + u(rng);
    const double c = std::cos(r.heading), s = std::sin(r.heading);
    rig.world().placeBall(r.x + bx * c - by * s, r.y + bx * s + by * c);
    rig.run(request(Body::STAND), 0.2);
    const sim::ObjectTruth b0 = rig.world().ballTruth();
    int ticks = 0;
    rig.run(request(Body::KICK, bx, by, 0, 1), 6.0, [&] { return ++ticks > 10 && !rig.tree().isActive(); });
    bool fell = rig.fallen();
    rig.run(request(Body::STAND), 12.0, [&] {
      fell = fell || rig.fallen();
      const sim::ObjectTruth b = rig.world().ballTruth();
      return std::hypot(b.vx, b.vy) < 2;
    });
    const sim::ObjectTruth b1 = rig.world().ballTruth();
    falls += fell;
    dist.push_back(std::hypot(b1.x - b0.x, b1.y - b0.y) / 1000);
  }
  out.kickFalls = falls;
  out.kickMedian = median(dist);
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
      "kick-tries", po::value<int>()->default_value(5), "kicks per robot")(
      "random-seconds", po::value<double>()->default_value(60), "s of random omni-directional walking per robot")(
      "seed", po::value<unsigned>()->default_value(1), "sensor-noise, push, ball-placement and command seed");
  walk::addWalkOptions(desc);
  addRigOptions(desc);
  po::variables_map vm;
  if (const auto exit = options::parseToolCommandLine("variation_bench", argc, argv, desc, vm)) return *exit;
  try {
    const int robots = vm["robots"].as<int>();
    if (robots < 1) throw std::invalid_argument("--robots must be >= 1");
    const std::vector<std::string> profiles = split(vm["profiles"].as<std::string>());
    const std::vector<std::string> what = split(vm["what"].as<std::string>());
    for (const std::string& w : what)
      if (w != "walk" && w != "random" && w != "getup" && w != "kick")
        throw std::invalid_argument("--what: '" + w + "' is not one of walk, random, getup, kick");
    auto wants = [&](const char* w) { return std::find(what.begin(), what.end(), w) != what.end(); };
    const int getupTries = vm["getup-tries"].as<int>(), kickTries = vm["kick-tries"].as<int>();
    const std::vector<std::string> sides = split(vm["getup-sides"].as<std::string>());
    for (const std::string& s : sides)
      if (s != "front" && s != "back") throw std::invalid_argument("--getup-sides: '" + s + "' is not front or back");
    auto wantsSide = [&](bool front) { return std::find(sides.begin(), sides.end(), front ? "front" : "back") != sides.end(); };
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
        if (wants("random")) f.randomFalls = randomWalk(o, randomSeconds);
        if (wants("getup")) {
          TrialOptions t;
          t.config = rigConfig(o);
          t.robotSeed = f.seed;
          f.frontUp = f.backUp = 0;
          for (const bool front : {true, false}) {
            if (!wantsSide(front)) continue;  // its count stays 0 and is not printed
            for (const TrialCondition& c : scenarioConditions(seed, getupTries, front))
              (front ? f.frontUp : f.backUp) += runGetupTrial(scripts, c, t).stood;
          }
        }
        if (wants("kick")) kicks(o, kickTries, f);
        std::printf("  robot %2u: mass %.3f kg, sole friction %.2f, strength %.2f-%.2f |", f.seed, f.mass, f.friction,
                    f.minStrength, f.maxStrength);
        if (wants("walk")) std::printf(" forward %s %.1f cm/s |", f.walkFell ? "FELL" : "", f.speed);
        if (wants("random")) std::printf(" random %.0f s: %d fall(s) |", randomSeconds, f.randomFalls);
        if (wants("getup") && wantsSide(true)) std::printf(" get-up front %d/%d |", f.frontUp, getupTries);
        if (wants("getup") && wantsSide(false)) std::printf(" get-up back %d/%d |", f.backUp, getupTries);
        if (wants("kick")) std::printf(" kick %d/%d fell, median %.2f m", f.kickFalls, kickTries, f.kickMedian);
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
      if (wants("kick")) {
        const std::vector<double> kf = column([](const RobotFigures& f) { return f.kickFalls; });
        const std::vector<double> kd = column([](const RobotFigures& f) { return f.kickMedian; });
        std::printf("  forward kick: falls per robot median %.1f/%d, worst %.0f/%d; distance (per-robot medians) "
                    "median %.2f m, worst %.2f m\n",
                    median(kf), kickTries, *std::max_element(kf.begin(), kf.end()), kickTries, median(kd),
                    *std::min_element(kd.begin(), kd.end()));
      }
      std::fflush(stdout);
    }
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "variation_bench: " << e.what() << '\n';
    return 2;
  }
}
