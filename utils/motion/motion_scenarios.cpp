// motion_scenarios: runs runswift's motion generators against the simulator in process, in
// lockstep (SimRig), and prints the figures of issue 7: walk speeds, robustness, kicks,
// get-ups, odometry error and joint temperatures. Every scenario starts the robot standing
// at the field centre facing +x.
//
//   motion_scenarios forward [--forward 60] [--distance 5000] [--record walk.csv]
//   motion_scenarios --help        (every scenario and option)
#include <boost/program_options.hpp>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "Recorder.hpp"
#include "SimRig.hpp"
#include "utils/llog.hpp"

namespace po = boost::program_options;
using namespace motiontools;
using Body = ActionCommand::Body;

namespace {

ActionCommand::All walkRequest(double forward, double left, double turn, Body::ActionType a = Body::FAST) {
  ActionCommand::All r;
  r.body.actionType = a;
  r.body.forward = static_cast<std::int32_t>(std::lround(forward));
  r.body.left = static_cast<std::int32_t>(std::lround(left));
  r.body.turn = static_cast<float>(turn);
  r.body.power = 1.0f;
  return r;
}

ActionCommand::All standRequest() {
  ActionCommand::All r;
  r.body.actionType = Body::STAND;
  return r;
}

struct Context {
  po::variables_map vm;
  RigOptions rig;
  std::unique_ptr<Recorder> recorder;

  std::unique_ptr<SimRig> makeRig() {
    auto r = std::make_unique<SimRig>(rig);
    if (recorder) {
      Recorder* rec = recorder.get();
      SimRig* p = r.get();
      r->onTick([rec, p] { rec->write(*p); });
    }
    return r;
  }
};

// Stands for a second so the robot settles, then walks.
void settle(SimRig& rig) { rig.run(standRequest(), 1.0); }

int forward(Context& c) {
  const double f = c.vm["forward"].as<double>();
  const double distance = c.vm["distance"].as<double>();
  auto rig = c.makeRig();
  settle(*rig);
  const sim::ObjectTruth start = rig->truth();
  double maxTime = c.vm["timeout"].as<double>();
  double t0 = rig->seconds();
  // Speed is measured after the walk has reached its step length (1 m in), over the rest.
  double tMeasure = -1, xMeasure = 0;
  bool fell = false;
  rig->run(walkRequest(f, 0, 0), maxTime, [&] {
    const sim::ObjectTruth t = rig->truth();
    const double d = t.x - start.x;
    if (tMeasure < 0 && d > 1000) tMeasure = rig->seconds(), xMeasure = t.x;
    if (t.fallen) fell = true;
    return fell || d >= distance;
  });
  const sim::ObjectTruth end = rig->truth();
  const double total = end.x - start.x;
  const double elapsed = rig->seconds() - t0;
  std::printf("forward %.0f mm/step: %s after %.1f s, %.0f mm along x, %.0f mm sideways, heading %.1f deg\n", f,
              fell ? "FELL" : "upright", elapsed, total, end.y - start.y, end.heading * 180 / M_PI);
  if (tMeasure > 0 && rig->seconds() > tMeasure + 1)
    std::printf("  sustained speed over the last %.0f mm: %.1f cm/s (average from the start %.1f cm/s)\n",
                end.x - xMeasure, (end.x - xMeasure) / (rig->seconds() - tMeasure) / 10, total / elapsed / 10);
  const walk::FastWalkState& s = rig->fastWalk().state();
  std::printf("  steps %llu, re-timed by the CoP zero crossing %llu (%.0f%%), IK out of reach %llu, clamped %llu\n",
              static_cast<unsigned long long>(s.steps), static_cast<unsigned long long>(s.syncedSteps),
              s.steps ? 100.0 * s.syncedSteps / s.steps : 0.0,
              static_cast<unsigned long long>(rig->fastWalk().legs().unreachable()),
              static_cast<unsigned long long>(rig->fastWalk().legs().clamped()));
  return fell ? 1 : 0;
}

}  // namespace

int main(int argc, char** argv) {
  po::options_description desc("motion_scenarios <scenario> [options]\nscenarios: forward");
  desc.add_options()("help,h", "print the options and exit")(
      "scenario", po::value<std::string>(), "the scenario to run")(
      "seed", po::value<unsigned>()->default_value(1), "random seed (sensor noise, random commands)")(
      "no-noise", po::bool_switch(), "ideal sensors instead of the §6.14 accuracies")(
      "record", po::value<std::string>(), "write a walk recording (CSV) for motion_plot")(
      "forward", po::value<double>()->default_value(60), "forward, mm/step")(
      "distance", po::value<double>()->default_value(5000), "distance to walk, mm")(
      "timeout", po::value<double>()->default_value(60), "give up after this many simulated seconds");
  walk::addWalkOptions(desc);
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
    c.rig.walk = walk::walkConfig(c.vm);
    c.rig.seed = c.vm["seed"].as<unsigned>();
    c.rig.sensorNoise = !c.vm["no-noise"].as<bool>();
    if (c.vm.count("record")) c.recorder = std::make_unique<Recorder>(c.vm["record"].as<std::string>());
    const std::string s = c.vm["scenario"].as<std::string>();
    if (s == "forward") return forward(c);
    std::cerr << "motion_scenarios: unknown scenario '" << s << "' (see --help)\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "motion_scenarios: " << e.what() << '\n';
    return 2;
  }
}
