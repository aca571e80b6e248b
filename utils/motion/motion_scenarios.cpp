// motion_scenarios: runs runswift's motion generators against the simulator in process, in
// lockstep (SimRig), and prints the figures of issue 7: walk speeds, robustness, kicks,
// get-ups, odometry error and joint temperatures. Every scenario starts the robot standing
// at the field centre facing +x.
//
//   motion_scenarios forward [--forward 60] [--distance 5000] [--record walk.csv]
//   motion_scenarios forward --walk slow      (SlowWalk, §6.7: also sideways, turn, walk, random)
//   motion_scenarios --help        (every scenario and option)
#include <boost/program_options.hpp>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "OdometryTrial.hpp"
#include "Recorder.hpp"
#include "Scenarios.hpp"
#include "SimRig.hpp"
#include "motion/generator/Poses.hpp"
#include "utils/llog.hpp"

namespace po = boost::program_options;
using namespace motiontools;
using Body = ActionCommand::Body;

namespace {

ActionCommand::All walkRequest(double forward, double left, double turn, Body::ActionType a = Body::FAST) {
  return bodyRequest(a, forward, left, turn);
}

// Stands for a second so the robot settles, then walks.
void settle(SimRig& rig) { rig.run(bodyRequest(Body::STAND), 1.0); }

struct Context {
  po::variables_map vm;
  RigOptions rig;
  std::unique_ptr<Recorder> recorder;
  bool slow = false;  // --walk slow: SLOW (SlowWalk, §6.7) instead of FAST

  // The walk request of the chosen walk. SlowWalk walks at power 0 (§6.7: power > 0.01 kicks).
  ActionCommand::All walk(double f, double l, double t) const {
    ActionCommand::All r = walkRequest(f, l, t, slow ? Body::SLOW : Body::FAST);
    if (slow) r.body.power = 0;
    return r;
  }
  double maxForward() const { return slow ? rig.walk.slow.maxForwardMm : rig.walk.fast.maxForwardMm; }
  double maxBackward() const { return slow ? rig.walk.slow.maxBackwardMm : rig.walk.fast.maxBackwardMm; }
  double maxLeft() const { return slow ? rig.walk.slow.maxLeftMm : rig.walk.fast.maxLeftMm; }
  double maxTurn() const { return slow ? rig.walk.slow.maxTurnRad : rig.walk.fast.maxTurnRad; }

  std::unique_ptr<SimRig> makeRig() {
    auto r = std::make_unique<SimRig>(rig);
    if (recorder) {
      Recorder* rec = recorder.get();
      SimRig* p = r.get();
      r->onTick([rec, p] { rec->write(*p); });
    }
    return r;
  }
  // A new rig that has stood for a second (settle): where the walking scenarios start.
  std::unique_ptr<SimRig> settledRig() {
    auto r = makeRig();
    settle(*r);
    return r;
  }
};

int forward(Context& c) {
  const double f = c.vm.count("forward") ? c.vm["forward"].as<double>() : c.maxForward();
  const double distance = c.vm.count("distance") ? c.vm["distance"].as<double>() : c.slow ? 2000 : 5000;
  auto rig = c.settledRig();
  const sim::ObjectTruth start = rig->truth();
  double maxTime = c.vm.count("timeout") ? c.vm["timeout"].as<double>() : c.slow ? 150 : 60;
  // SlowWalk reaches its step at once; FastWalk ramps up over the first metre.
  const double measureFrom = c.slow ? 200 : 1000;
  double t0 = rig->seconds();
  // Speed is measured after the walk has reached its step length (1 m in), over the rest.
  double tMeasure = -1, xMeasure = 0;
  bool fell = false;
  rig->run(c.walk(f, 0, 0), maxTime, [&] {
    const sim::ObjectTruth t = rig->truth();
    const double d = t.x - start.x;
    if (tMeasure < 0 && d > measureFrom) tMeasure = rig->seconds(), xMeasure = t.x;
    if (t.fallen) fell = true;
    return fell || d >= distance;
  });
  const sim::ObjectTruth end = rig->truth();
  const double total = end.x - start.x;
  const double elapsed = rig->seconds() - t0;
  std::printf("%sforward %.0f mm/step: %s after %.1f s, %.0f mm along x, %.0f mm sideways, heading %.1f deg\n",
              c.slow ? "SlowWalk " : "", f,
              fell ? "FELL" : "upright", elapsed, total, end.y - start.y, end.heading * 180 / M_PI);
  if (!fell && total < distance) std::printf("  did not reach %.0f mm within %.0f s\n", distance, maxTime);
  if (tMeasure > 0 && rig->seconds() > tMeasure + 1)
    std::printf("  sustained speed over the last %.0f mm: %.1f cm/s (average from the start %.1f cm/s)\n",
                end.x - xMeasure, (end.x - xMeasure) / (rig->seconds() - tMeasure) / 10, total / elapsed / 10);
  if (c.slow) return fell ? 1 : 0;  // the step counts below are FastWalk's
  const walk::FastWalkState& s = rig->fastWalk().state();
  std::printf("  steps %llu, re-timed by the CoP zero crossing %llu (%.0f%%), IK out of reach %llu, clamped %llu\n",
              static_cast<unsigned long long>(s.steps), static_cast<unsigned long long>(s.syncedSteps),
              s.steps ? 100.0 * s.syncedSteps / s.steps : 0.0,
              static_cast<unsigned long long>(rig->fastWalk().legs().unreachable()),
              static_cast<unsigned long long>(rig->fastWalk().legs().clamped()));
  return fell ? 1 : 0;
}

// Walks with a constant (forward, left, turn) for --seconds and prints the velocity the ground
// truth shows over the second half (after the walk has reached its step sizes).
int constantWalk(Context& c, double f, double l, double t, const char* what) {
  const double seconds = c.vm["seconds"].as<double>();
  // Room ahead for a forward walk, behind for a backward one (the goals are at +-3025 mm).
  c.rig.x = f > 0 ? -2600 : f < 0 ? 2600 : 0;
  auto rig = c.settledRig();
  bool fell = false;
  sim::ObjectTruth mid{};
  double tMid = -1;
  const double tStart = rig->seconds();
  double headingTravelled = 0, lastHeading = rig->truth().heading;
  rig->run(c.walk(f, l, t), seconds, [&] {
    const sim::ObjectTruth now = rig->truth();
    headingTravelled += std::remainder(now.heading - lastHeading, 2 * M_PI);
    lastHeading = now.heading;
    if (tMid < 0 && rig->seconds() - tStart >= seconds / 2) tMid = rig->seconds(), mid = now, headingTravelled = 0;
    fell = now.fallen;
    return fell;
  });
  const sim::ObjectTruth end = rig->truth();
  const double dt = rig->seconds() - tMid;
  // Velocity in the robot's own frame at the middle heading.
  const double dx = end.x - mid.x, dy = end.y - mid.y, h = mid.heading + headingTravelled / 2;
  const double vf = (dx * std::cos(h) + dy * std::sin(h)) / dt, vl = (-dx * std::sin(h) + dy * std::cos(h)) / dt;
  std::printf("%s%s (forward %.0f mm/step, left %.0f mm/step, turn %.3f rad/step) for %.0f s: %s\n",
              c.slow ? "SlowWalk " : "", what, f, l, t, seconds, fell ? "FELL" : "upright");
  if (!fell && tMid > 0)
    std::printf("  over the last %.0f s: forward %.1f cm/s, left %.1f cm/s, turn %.1f deg/s\n", dt, vf / 10, vl / 10,
                headingTravelled / dt * 180 / M_PI);
  return fell ? 1 : 0;
}

// 5 minutes (--seconds) of random omni-directional commands, each held for 1-3 s; one in ten
// asks to stand still. Far from the centre the command turns the robot back towards it, so it
// stays on the carpet. A fall is counted and the robot put back on its feet.
int randomWalk(Context& c) {
  const double seconds = c.vm["seconds"].as<double>();
  c.rig.x = 0;
  auto rig = c.settledRig();
  std::mt19937 rng(c.rig.seed);
  std::uniform_real_distribution<double> u(-1, 1), hold(1, 3), p(0, 1);
  struct {
    double maxForwardMm, maxBackwardMm, maxLeftMm, maxTurnRad;
  } w{c.maxForward(), c.maxBackward(), c.maxLeft(), c.maxTurn()};
  int falls = 0, commands = 0;
  double walked = 0;
  sim::ObjectTruth last = rig->truth();
  const double end = rig->seconds() + seconds;
  while (rig->seconds() < end) {
    const sim::ObjectTruth now = rig->truth();
    double f, l, t;
    const double r = std::hypot(now.x, now.y);
    if (r > 1800) {
      // Home: turn towards the centre, walking forward once roughly facing it.
      const double err = std::remainder(std::atan2(-now.y, -now.x) - now.heading, 2 * M_PI);
      t = std::clamp(err, -1.0, 1.0) * w.maxTurnRad;
      f = std::abs(err) < 0.6 ? w.maxForwardMm : 0;
      l = 0;
    } else if (p(rng) < 0.1) {
      f = l = t = 0;
    } else {
      f = u(rng) > 0 ? u(rng) * u(rng) > 0 ? std::abs(u(rng)) * w.maxForwardMm : -std::abs(u(rng)) * w.maxBackwardMm
                     : std::abs(u(rng)) * w.maxForwardMm;
      l = u(rng) * w.maxLeftMm;
      t = u(rng) * w.maxTurnRad;
    }
    ++commands;
    const double h = r > 1800 ? 1.0 : hold(rng);
    bool fell = false;
    rig->run(c.walk(f, l, t), h, [&] {
      const sim::ObjectTruth n = rig->truth();
      walked += std::hypot(n.x - last.x, n.y - last.y);
      last = n;
      fell = n.fallen;
      return fell;
    });
    if (fell) {
      ++falls;
      std::printf("  FELL at %.1f s (command forward %.0f left %.0f turn %.2f)\n", rig->seconds(), f, l, t);
      const sim::ObjectTruth n = rig->truth();
      JointValues stand;
      stand.angles = poses::stand();
      stand.stiffnesses.fill(1);
      rig->world().placeRobot(0, n.x, n.y, n.heading, stand);
      rig->tree().reset();
      settle(*rig);
      last = rig->truth();
    }
  }
  std::printf("%srandom walk: %.0f s, %d commands, %.1f m walked, %d fall(s)\n", c.slow ? "SlowWalk " : "", seconds, commands, walked / 1000, falls);
  return falls ? 1 : 0;
}

// Stop and start (§6.8.5): full speed for 3 s, then STAND (the walk is asked to stop and must
// finish its step), stand 1 s, and again, --tries times. Prints how long and how far the
// robot took to stop.
int stopStart(Context& c) {
  const int tries = c.vm["tries"].as<int>();
  const walk::FastWalkConfig& w = c.rig.walk.fast;
  auto rig = c.settledRig();
  int falls = 0;
  double sumStop = 0, maxStop = 0, sumDist = 0;
  for (int i = 0; i < tries && !rig->fallen(); ++i) {
    rig->run(walkRequest(w.maxForwardMm, 0, 0), 3.0, [&] { return rig->fallen(); });
    const sim::ObjectTruth a = rig->truth();
    const double t0 = rig->seconds();
    double stopped = -1;
    rig->run(bodyRequest(Body::STAND), 4.0, [&] {
      if (stopped < 0 && !rig->fastWalk().isActive()) stopped = rig->seconds() - t0;
      return rig->fallen() || (stopped >= 0 && rig->seconds() - t0 > stopped + 1.0);
    });
    const sim::ObjectTruth b = rig->truth();
    if (rig->fallen()) ++falls;
    std::printf("  try %d: stopped after %.2f s, %.0f mm%s\n", i + 1, stopped, b.x - a.x, rig->fallen() ? " FELL" : "");
    sumStop += stopped;
    maxStop = std::max(maxStop, stopped);
    sumDist += b.x - a.x;
    // Back to the start, standing, so that ten runs fit on the field, and settled as at the
    // first start. The teleport sets the robot down in poses::stand(), not the walk's crouch:
    // walking off 0.5 s later made variation seeds 1 and 8 fall under the realistic profile
    // (40 ms latency, the torque-speed line) in their second or third start, never in a stop.
    JointValues stand;
    stand.angles = poses::stand();
    stand.stiffnesses.fill(1);
    if (!rig->fallen()) rig->world().placeRobot(0, c.rig.x, c.rig.y, 0, stand);
    settle(*rig);
  }
  std::printf("stop/start x%d from %.0f mm/step: %s; the walk took %.2f s on average (max %.2f s) and %.0f mm to "
              "stop\n",
              tries, w.maxForwardMm, falls ? "FELL" : "no fall", sumStop / tries, maxStop, sumDist / tries);
  return falls ? 1 : 0;
}

// Turn at speed (§6.8.5, Fig 6.20/6.21): full speed forward, then a sharp turn while still
// asking for full speed (FastWalk slows before it turns), then straight on; left and right,
// --tries times each.
int turnAtSpeed(Context& c) {
  const int tries = c.vm["tries"].as<int>();
  const walk::FastWalkConfig& w = c.rig.walk.fast;
  c.rig.x = -1500;
  auto rig = c.settledRig();
  int falls = 0;
  double minForward = 1e9;
  for (int i = 0; i < 2 * tries && !rig->fallen(); ++i) {
    const double dir = i % 2 == 0 ? 1 : -1;
    rig->run(walkRequest(w.maxForwardMm, 0, 0), 3.0, [&] { return rig->fallen(); });
    rig->run(walkRequest(w.maxForwardMm, 0, dir * w.maxTurnRad), 1.8, [&] {
      minForward = std::min(minForward, rig->fastWalk().state().forward);
      return rig->fallen();
    });
    if (rig->fallen()) ++falls;
  }
  std::printf("turn at speed x%d (forward %.0f mm/step, then turn %.2f rad/step each way): %s; forward dropped to "
              "%.0f mm/step during the turns\n",
              2 * tries, w.maxForwardMm, w.maxTurnRad, falls ? "FELL" : "no fall", minForward);
  return falls ? 1 : 0;
}

// Odometry against the ground truth (§6.8.1 step 12; OdometryTrial): per leg, the error of the
// odometry's end point relative to the true one, per metre walked, and the heading error per
// radian turned; and the slip each component really had (true / walked), which is what
// walk.fast.slip* should be.
int odometryScenario(Context& c) {
  Recorder* rec = c.recorder.get();
  const OdometryResult r = runOdometryLegs(c.rig, [rec](SimRig& rig) {
    if (rec) rig.onTick([rec, &rig] { rec->write(rig); });
  });
  for (const OdometryLeg& l : r.legs)
    std::printf("  %-10s true (%6.0f, %6.0f) mm %6.1f deg; odometry (%6.0f, %6.0f) mm %6.1f deg: %5.0f mm off "
                "(%4.1f%% of a %4.0f mm path), heading %5.1f deg off%s\n",
                l.name.c_str(), l.trueX, l.trueY, l.trueTurnRad * 180 / M_PI, l.odoX, l.odoY, l.odoTurnRad * 180 / M_PI,
                l.errorMm, l.pathMm > 1 ? 100 * l.errorMm / l.pathMm : 0.0, l.pathMm,
                (l.odoTurnRad - l.trueTurnRad) * 180 / M_PI, l.fell ? " FELL" : "");
  std::printf("odometry: %.1f mm of position error per metre walked (%.0f mm over %.1f m); %.1f deg of heading "
              "error per 100 deg turned\n",
              r.errorPerMetre(), r.errorMm, r.pathMm / 1000, r.headingPer100());
  const walk::FastWalkConfig& w = c.rig.walk.fast;
  std::printf("  measured slip (true / walked): forward %.3f, left %.3f, turn %.3f (configured %.2f, %.2f, %.2f); "
              "backward %.3f, turn while walking (arc, omni) %.3f\n",
              r.slipForward, r.slipLeft, r.slipTurnSpot, w.slipForward, w.slipLeft, w.slipTurn, r.slipBackward,
              r.slipTurnWalking);
  return r.fell ? 1 : 0;
}

// Joint temperatures after --seconds (5 minutes) of walking at full speed from the simulator's
// thermal model (27 C ambient): back and forth between (-2000, 0) and (2000, 0), steering
// towards the far end (the heading error turns the walk; a large one stops it to turn on the
// spot), so the robot stays on the carpet and clear of the goals.
int temperatures(Context& c) {
  const double seconds = c.vm["seconds"].as<double>();
  const walk::FastWalkConfig& w = c.rig.walk.fast;
  c.rig.x = -2000;
  auto rig = c.settledRig();
  const double end = rig->seconds() + seconds;
  double goalX = 2000, walked = 0;
  sim::ObjectTruth last = rig->truth();
  int legs = 0;
  while (rig->seconds() < end && !rig->fallen()) {
    const sim::ObjectTruth t = rig->truth();
    walked += std::hypot(t.x - last.x, t.y - last.y);
    last = t;
    if (std::abs(t.x - goalX) < 150) goalX = -goalX, ++legs;
    const double err = std::remainder(std::atan2(-t.y, goalX - t.x) - t.heading, 2 * M_PI);
    const double turn = std::clamp(err, -1.0, 1.0) * w.maxTurnRad;
    const double forward = std::abs(err) < 0.5 ? w.maxForwardMm : 0;
    rig->tick(walkRequest(forward, 0, turn));
  }
  const bool fell = rig->fallen();
  const SensorValues& s = rig->sensors();
  std::printf("joint temperatures after %.0f s of walking at up to %.0f mm/step, %.0f m in %d lengths%s (deg C, "
              "ambient 27):\n",
              seconds, w.maxForwardMm, walked / 1000, legs, fell ? " (FELL)" : "");
  float hottest = 0;
  std::size_t hot = 0;
  for (std::size_t j = 0; j < body::Joints::NUM; ++j) {
    std::printf("  %-15s %5.1f\n", std::string(body::Joints::names[j]).c_str(), s.jointTemperatures[j]);
    if (s.jointTemperatures[j] > hottest) hottest = s.jointTemperatures[j], hot = j;
  }
  std::printf("hottest: %s at %.1f C\n", std::string(body::Joints::names[hot]).c_str(), hottest);
  return fell ? 1 : 0;
}

}  // namespace

int main(int argc, char** argv) {
  po::options_description desc("motion_scenarios <scenario> [options]\nscenarios: forward walk sideways turn random stopstart turnatspeed odometry temperature kick getup");
  desc.add_options()("help,h", "print the options and exit")(
      "scenario", po::value<std::string>(), "the scenario to run")(
      "seed", po::value<unsigned>()->default_value(1), "random seed (sensor noise, random commands)")(
      "no-noise", po::bool_switch(), "ideal sensors instead of the §6.14 accuracies")(
      "record", po::value<std::string>(), "write a walk recording (CSV) for motion_plot")(
      "forward", po::value<double>(), "forward, mm/step (default: the walk's limit; walk: 0)")(
      "distance", po::value<double>(), "distance to walk, mm (default 5000; SlowWalk 2000)")(
      "left", po::value<double>()->default_value(30), "left, mm/step")(
      "turn", po::value<double>()->default_value(0.35), "turn, rad/step")(
      "seconds", po::value<double>()->default_value(10), "how long to walk, s")(
      "tries", po::value<int>()->default_value(10), "repetitions")(
      "timeout", po::value<double>(), "give up after this many simulated seconds (default 60; SlowWalk 150)")(
      "kick", po::value<std::string>()->default_value("forward"), "kick: forward, side or backward")(
      "kick-action", po::value<std::string>()->default_value("kick"),
      "kick: ask for it as KICK (the kick generator) or as SLOW with power (SlowWalk's kick, §6.10)")(
      "walk", po::value<std::string>()->default_value("fast"), "the walk of the walking scenarios: fast or slow")(
      "foot", po::value<std::string>()->default_value("right"), "kick: the kicking foot, left or right")(
      "power", po::value<double>()->default_value(1.0), "kick: power 0..1 (§6.10.1)")(
      "ball-error", po::value<double>()->default_value(15), "kick: the ball within +- this of its spot, mm")(
      "side", po::value<std::string>()->default_value("front"), "getup: fall onto the front or back");
  walk::addWalkOptions(desc);
  addRigOptions(desc);
  po::positional_options_description pos;
  pos.add("scenario", 1);
  Context c;
  try {
    po::store(po::command_line_parser(argc, argv).options(desc).positional(pos).run(), c.vm);
    po::notify(c.vm);
    if (c.vm.count("help") || !c.vm.count("scenario")) {
      std::cout << desc << '\n';
      return c.vm.count("help") ? 0 : 2;
    }
    readWalkConfigFile(desc, c.vm);
    c.rig.walk = walk::walkConfig(c.vm);
    c.rig.seed = c.vm["seed"].as<unsigned>();
    c.rig.sensorNoise = !c.vm["no-noise"].as<bool>();
    readRigOptions(c.vm, c.rig);
    const std::string walkName = c.vm["walk"].as<std::string>();
    if (walkName != "fast" && walkName != "slow")
      throw std::invalid_argument("--walk '" + walkName + "': must be fast or slow");
    c.slow = walkName == "slow";
    if (c.vm.count("record")) c.recorder = std::make_unique<Recorder>(c.vm["record"].as<std::string>());
    const std::string s = c.vm["scenario"].as<std::string>();
    if (s == "forward") return forward(c);
    if (s == "walk")
      return constantWalk(c, c.vm.count("forward") ? c.vm["forward"].as<double>() : 0, c.vm["left"].as<double>(),
                          c.vm["turn"].as<double>(),
                          "walk");
    if (s == "random") return randomWalk(c);
    if (s == "odometry") return odometryScenario(c);
    if (s == "temperature") return temperatures(c);
    if (s == "stopstart") return stopStart(c);
    if (s == "turnatspeed") return turnAtSpeed(c);
    if (s == "sideways") return constantWalk(c, 0, c.vm["left"].as<double>(), 0, "sideways");
    if (s == "turn") return constantWalk(c, 0, 0, c.vm["turn"].as<double>(), "turn on the spot");
    if (s == "kick") return kickScenario(c.vm, c.rig);
    if (s == "getup") return getupScenario(c.vm, c.rig);
    std::cerr << "motion_scenarios: unknown scenario '" << s << "' (see --help)\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "motion_scenarios: " << e.what() << '\n';
    return 2;
  }
}
