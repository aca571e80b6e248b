#include "WorldSetup.hpp"

#include <cmath>

#include "MjcfText.hpp"

#ifndef RUNSWIFT_SOURCE_DIR_DEFAULT
#define RUNSWIFT_SOURCE_DIR_DEFAULT "."
#endif

namespace sim {

std::string defaultConfigPath() { return std::string(RUNSWIFT_SOURCE_DIR_DEFAULT) + "/config/simulator/spl2010.cfg"; }

std::vector<RobotSetup> kickOffSetups(int n) {
  if (n < 1 || n > mjcf::MAX_ROBOTS)
    throw ConfigError("the simulator holds 1 to " + std::to_string(mjcf::MAX_ROBOTS) + " robots, not " +
                      std::to_string(n));
  // Per team: one near the centre circle, two further back on either side (mm).
  const double spots[3][2] = {{900, 0}, {1800, 900}, {1800, -900}};
  std::vector<RobotSetup> out;
  for (int i = 0; i < n; ++i) {
    RobotSetup s;
    const bool red = i % 2 == 0;
    const int k = i / 2;
    s.team = red ? Team::Red : Team::Blue;
    s.x = (red ? -1 : 1) * spots[k][0];
    s.y = (red ? 1 : -1) * spots[k][1];
    s.theta = red ? 0 : M_PI;
    s.pose = standPose(1.0f);
    out.push_back(s);
  }
  return out;
}

}  // namespace sim
