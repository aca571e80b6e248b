// Shared set-up for the tests that run a SimWorld: the shipped settings and one robot.
#pragma once

#include <cmath>

#include "SimWorld.hpp"
#include "WorldSetup.hpp"
#include "types/Coords.hpp"

namespace simtest {

inline sim::SimConfig config() { return sim::loadSimulatorConfig(sim::defaultConfigPath()); }

inline sim::RobotSetup standingAt(double x, double y, double theta, sim::Team team = sim::Team::Red) {
  sim::RobotSetup s;
  s.team = team;
  s.x = x;
  s.y = y;
  s.theta = theta;
  s.pose = sim::standPose(1.0f);
  return s;
}

// Steps `seconds` holding `pose`; returns the number of cycles the robot spent fallen.
inline int hold(sim::SimWorld& w, int robot, const JointValues& pose, double seconds) {
  int fallen = 0;
  for (int c = 0; c < static_cast<int>(std::lround(seconds * 100)); ++c) {
    w.command(robot, pose);
    w.step10ms();
    fallen += w.fallen(robot) ? 1 : 0;
  }
  return fallen;
}

}  // namespace simtest
