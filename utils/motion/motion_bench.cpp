// motion_bench: the Motion thread's compute per 10 ms tick (the generator tree: fall guard,
// distributed generator, FastWalk with its IK, clipping) while FastWalk walks. The DCM cycle
// is 10 ms (§6.3); the target is a p99 under 50 us.
//
//   motion_bench [--seconds 30] [--repeat 5]
//
// 1. in the loop: the tree's time each tick while the simulator walks the robot (forward, then
//    omni-directional commands), physics excluded;
// 2. replayed: the same sensor frames fed again to a fresh tree --repeat times, back to back,
//    so the figures do not include the cache misses the physics step causes between ticks.
#include <boost/program_options.hpp>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <iostream>
#include <random>
#include <vector>

#include "SimRig.hpp"
#include "utils/options.hpp"

namespace po = boost::program_options;
using namespace motiontools;
using Body = ActionCommand::Body;

namespace {

void report(const char* what, std::vector<long> ns) {
  std::sort(ns.begin(), ns.end());
  auto q = [&](double p) { return ns[static_cast<std::size_t>(p * static_cast<double>(ns.size() - 1))] / 1000.0; };
  std::printf("%-34s %7zu ticks: median %6.1f us, p99 %6.1f us, p99.9 %6.1f us, max %6.1f us\n", what, ns.size(),
              q(0.5), q(0.99), q(0.999), ns.back() / 1000.0);
}

ActionCommand::All walkCommand(double f, double l, double t) {
  ActionCommand::All r;
  r.body.actionType = Body::FAST;
  r.body.forward = static_cast<std::int32_t>(f);
  r.body.left = static_cast<std::int32_t>(l);
  r.body.turn = static_cast<float>(t);
  return r;
}

}  // namespace

int main(int argc, char** argv) {
  po::options_description desc("motion_bench [options]");
  desc.add_options()("help,h", "print the options and exit")(
      "seconds", po::value<double>()->default_value(30), "simulated seconds of walking")(
      "repeat", po::value<int>()->default_value(5), "replays of the recorded sensor frames");
  po::variables_map vm;
  if (const auto exit = options::parseToolCommandLine("motion_bench", argc, argv, desc, vm)) return *exit;
  const double seconds = vm["seconds"].as<double>();
  RigOptions o;
  o.x = -2000;
  SimRig rig(o);
  std::vector<SensorValues> frames;
  std::vector<ActionCommand::All> requests;
  std::vector<long> inLoop;
  rig.onTick([&] { inLoop.push_back(rig.lastTickNs()); });
  const ActionCommand::All stand = bodyRequest(Body::STAND);
  rig.run(stand, 1.0);
  inLoop.clear();
  // A third straight ahead at full speed, the rest omni-directional commands held for 1-3 s.
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> u(-1, 1), hold(1, 3);
  const double end = rig.seconds() + seconds;
  ActionCommand::All r = walkCommand(70, 0, 0);
  double until = rig.seconds() + seconds / 3;
  while (rig.seconds() < end && !rig.fallen()) {
    if (rig.seconds() >= until) {
      r = walkCommand(u(rng) * 50, u(rng) * 25, u(rng) * 0.3);
      until = rig.seconds() + hold(rng);
    }
    frames.push_back(rig.sensors());
    requests.push_back(r);
    rig.tick(r);
  }
  std::printf("FastWalk in the simulator, %.0f s (%s)\n", seconds, rig.fallen() ? "FELL" : "no fall");
  report("tree per tick, in the loop:", inLoop);

  std::vector<long> replay, straight, omni;
  for (int k = 0; k < vm["repeat"].as<int>(); ++k) {
    SimRig fresh(o);  // a new tree in the same state as the loop's at its start
    Odometry odo;
    Generator& tree = fresh.tree();
    for (int i = 0; i < 100; ++i) tree.makeJoints(stand, fresh.sensors(), odo);
    for (std::size_t i = 0; i < frames.size(); ++i) {
      const auto t0 = std::chrono::steady_clock::now();
      const JointValues j = tree.makeJoints(requests[i], frames[i], odo);
      const auto t1 = std::chrono::steady_clock::now();
      replay.push_back(std::chrono::duration_cast<std::chrono::nanoseconds>(t1 - t0).count());
      (requests[i].body.turn == 0 && requests[i].body.left == 0 ? straight : omni).push_back(replay.back());
      if (j.angles[0] > 100) std::printf("?");  // keep the result alive
    }
  }
  report("tree per tick, replayed frames:", replay);
  report("  ... walking straight:", straight);
  report("  ... omni-directional:", omni);
  return 0;
}
