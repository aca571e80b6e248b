// Get-ups in the simulator (§6.11, §7.4): the robot stands under the Motion thread's own
// generator tree (makeStandardGenerators: fall guard, .pos get-ups, stand), is pushed over,
// and the tree's fall detection must bring it back to its feet with no help. Per try: where it
// landed, whether and when it stood again (upright, torso above 25 cm, for 2 s).
#include <mujoco/mujoco.h>

#include <cmath>
#include <cstdio>
#include <random>
#include <string>

#include "Scenarios.hpp"
#include "WorldSetup.hpp"
#include "motion/generator/DistributedGenerator.hpp"
#include "motion/generator/Poses.hpp"

namespace motiontools {

using Body = ActionCommand::Body;

namespace {

// Which way the torso faces the ground: +1 on its front, -1 on its back, 0 otherwise (the
// torso's x axis within 45 degrees of straight down or up).
int lying(sim::SimWorld& w) {
  const int torso = mj_name2id(w.model(), mjOBJ_BODY, "r0/torso");
  const double xz = w.data()->xmat[9 * torso + 6];  // world z of the torso's x axis
  return xz < -0.7 ? 1 : xz > 0.7 ? -1 : 0;
}

}  // namespace

int getupScenario(const boost::program_options::variables_map& vm, RigOptions o) {
  const std::string side = vm["side"].as<std::string>();
  if (side != "front" && side != "back") {
    std::fprintf(stderr, "motion_scenarios: --side '%s': must be front or back\n", side.c_str());
    return 2;
  }
  const int tries = vm["tries"].as<int>();
  const double timeout = vm["timeout"].as<double>();
  const bool front = side == "front";
  std::mt19937 rng(o.seed);
  std::uniform_real_distribution<double> u(-1, 1);
  int stood = 0, landedRight = 0;
  double sumTime = 0;
  for (int i = 0; i < tries; ++i) {
    sim::SimConfig config = sim::loadSimulatorConfig(o.simConfig.empty() ? sim::defaultConfigPath() : o.simConfig);
    config.sensors.seed = static_cast<unsigned>(rng());
    if (o.sensorNoise) {
      config.sensors.accelNoise = 0.01f;
      config.sensors.gyroNoise = 0.05f;
      config.sensors.fsrNoise = 0.2f;
    }
    sim::RobotSetup r;
    r.pose.angles = poses::stand();
    r.pose.stiffnesses.fill(1.0f);
    sim::SimWorld w(config, {r});
    w.placeBall(3500, 2500);  // a corner of the carpet, out of the way
    auto tree = makeStandardGenerators(o.posDir.empty() ? defaultPosDir() : o.posDir);
    ActionCommand::All stand;
    stand.body.actionType = Body::STAND;
    auto tick = [&] {
      Odometry odo;
      w.command(0, tree->makeJoints(stand, w.sensors(0), odo));
      w.step10ms();
    };
    for (int k = 0; k < 100; ++k) tick();
    // Pushed at the chest: forwards 3-5 N s for the front, backwards for the back, a little
    // sideways too.
    w.push(0, {(front ? 1 : -1) * (4 + u(rng)), u(rng), 0}, 0.1);
    const double t0 = w.timeUs() / 1e6;
    int landed = 0, upFor = 0;
    double tUp = -1;
    bool wasDown = false;
    while (w.timeUs() / 1e6 - t0 < timeout) {
      tick();
      const sim::ObjectTruth t = w.groundTruth().objects[0];
      if (!wasDown && t.fallen && w.timeUs() / 1e6 - t0 > 1.0) {
        wasDown = true;
        landed = lying(w);
      }
      if (wasDown && !t.fallen && t.z > 250) {
        if (upFor == 0) tUp = w.timeUs() / 1e6 - t0;
        if (++upFor >= 200) break;
      } else {
        upFor = 0;
      }
    }
    const bool ok = upFor >= 200;
    if (landed == (front ? 1 : -1)) ++landedRight;
    stood += ok;
    if (ok) sumTime += tUp;
    std::printf("  try %2d: landed %s; %s\n", i + 1, landed == 1 ? "on its front" : landed == -1 ? "on its back" : "on a side",
                ok ? ("standing again " + std::to_string(tUp).substr(0, 4) + " s after the push").c_str()
                   : "still down at the timeout");
  }
  std::printf("get-up from the %s: %d/%d stood up within %.0f s (%d/%d landed on the %s)%s\n", side.c_str(), stood,
              tries, timeout, landedRight, tries, side.c_str(),
              stood ? (", on average " + std::to_string(sumTime / stood).substr(0, 4) + " s after the push").c_str()
                    : "");
  return stood == tries ? 0 : 1;
}

}  // namespace motiontools
