// Ready-made world set-ups for the simulator's programs and tests.
#pragma once

#include <string>
#include <vector>

#include "FrameClock.hpp"
#include "SimWorld.hpp"

namespace sim {

// config/simulator/spl2010.cfg in the source tree the build was configured from.
std::string defaultConfigPath();

// n robots (1-6) standing in their own halves, red (even indices) at -x facing +x, blue
// (odd) at +x facing -x, in the STAND pose at full stiffness.
std::vector<RobotSetup> kickOffSetups(int n);

}  // namespace sim
