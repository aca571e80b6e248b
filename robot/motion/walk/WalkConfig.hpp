// The walks', kicks' and stand moves' configuration (keys walk.*, walk.slow.*, kick.*, motion.walk,
// motion.stand.*, motion.initial.*, motion.pickup.*), defaults in one
// place: the structs below. `addWalkOptions` declares every key with its default and help;
// `walkConfig` reads them back and checks their ranges, naming the key on error.
#pragma once

#include <string>

#include "motion/walk/FastWalkConfig.hpp"
#include "motion/walk/KickConfig.hpp"
#include "motion/walk/SlowWalkConfig.hpp"
#include "motion/walk/StandConfig.hpp"
#include "utils/ProgramOptionsFwd.hpp"

namespace walk {

struct WalkConfig {
  std::string walk = "Fast";  // motion.walk: what WALK means (Fast or Slow; [C] default Fast)
  FastWalkConfig fast;
  SlowWalkConfig slow;
  KickConfig kick;
  StandConfig stand;  // STAND, INITIAL and REF_PICKUP (motion.stand.*, motion.initial.*, motion.pickup.*)
};

void addWalkOptions(boost::program_options::options_description& desc);
// Throws std::invalid_argument naming the key and the allowed range.
WalkConfig walkConfig(const boost::program_options::variables_map& vm);

}  // namespace walk
