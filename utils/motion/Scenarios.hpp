// Scenarios of motion_scenarios that live in their own files: kicks, get-ups and the motion
// tick benchmark. Each prints its figures and returns the program's exit code.
#pragma once

#include <boost/program_options/variables_map.hpp>

#include "SimRig.hpp"

namespace motiontools {

// --tries kicks of --kick forward|side|backward at --power (as KICK, or as SLOW with power:
// --kick-action kick|slow), the ball placed at the kick's spot with a
// uniform error of up to --ball-error mm in x and y; prints distance, direction and spread.
int kickScenario(const boost::program_options::variables_map& vm, RigOptions rig);
// --tries falls (pushed onto the --side front|back) and the get-up each triggers; prints the
// success rate and how long a get-up took.
int getupScenario(const boost::program_options::variables_map& vm, RigOptions rig);

}  // namespace motiontools
