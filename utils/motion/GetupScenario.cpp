// Get-ups in the simulator (§6.11, §7.4): the robot stands under the Motion thread's own
// generator tree (fall guard, .pos get-ups, stand), is pushed over, and the tree's fall detection
// must bring it back to its feet with no help. Per try: where it landed, whether and when it
// stood again (upright, torso above 25 cm, for 2 s, and still standing 3 s later). The trial
// itself is GetupTrial's, shared with getup_tool and the motion tests.
#include <cstdio>
#include <string>

#include "GetupTrial.hpp"
#include "Scenarios.hpp"

namespace motiontools {

int getupScenario(const boost::program_options::variables_map& vm, RigOptions o) {
  const std::string side = vm["side"].as<std::string>();
  if (side != "front" && side != "back") {
    std::fprintf(stderr, "motion_scenarios: --side '%s': must be front or back\n", side.c_str());
    return 2;
  }
  const int tries = vm["tries"].as<int>();
  TrialOptions t;
  t.timeout = vm.count("timeout") ? vm["timeout"].as<double>() : 20;
  t.sensorNoise = o.sensorNoise;
  t.config = o.config;
  t.robotSeed = o.robotSeed;
  const bool front = side == "front";
  const GetupScripts scripts = loadGetupScripts(o.posDir.empty() ? defaultPosDir() : o.posDir);
  int stood = 0, landedRight = 0;
  double sumTime = 0;
  const std::vector<TrialCondition> conditions = scenarioConditions(o.seed, tries, front);
  for (int i = 0; i < tries; ++i) {
    const TrialResult r = runGetupTrial(scripts, conditions[static_cast<std::size_t>(i)], t);
    if (r.landed == (front ? 1 : -1)) ++landedRight;
    stood += r.stood;
    if (r.stood) sumTime += r.tUp;
    std::printf("  try %2d: landed %s; %s (%d get-up%s started)\n", i + 1,
                r.landed == 1 ? "on its front" : r.landed == -1 ? "on its back" : "on a side",
                r.stood ? ("standing again " + std::to_string(r.tUp).substr(0, 4) + " s after the push").c_str()
                        : "not standing for good at the timeout",
                r.getups, r.getups == 1 ? "" : "s");
  }
  std::printf("get-up from the %s: %d/%d stood up within %.0f s and stayed up %.0f s more (%d/%d landed on the %s)%s\n",
              side.c_str(), stood, tries, t.timeout, t.stableFor, landedRight, tries, side.c_str(),
              stood ? (", on average " + std::to_string(sumTime / stood).substr(0, 4) + " s after the push").c_str()
                    : "");
  return stood == tries ? 0 : 1;
}

}  // namespace motiontools
