// Installing the walks and kicks in the Motion thread's generator tree (§6.3.3).
//
//   auto d = std::make_unique<DistributedGenerator>();
//   ... STAND, INITIAL, .pos actions ...
//   walk::addWalkGenerators(*d, walk::walkConfig(vm));
//
// FAST is FastWalk; SLOW is SlowWalk, which kicks when power > 0.01 (§6.10); KICK is the
// omni-directional KickGenerator (§6.9); WALK is whichever motion.walk names; AL (§6.5) needs
// NaoQi's ALMotion, which this build has not got, so it falls back to FastWalk and says so
// once in the log. The walks leave the head to the HeadGenerator.
#pragma once

#include <memory>
#include <vector>

#include "motion/generator/Generator.hpp"
#include "motion/walk/WalkConfig.hpp"

namespace walk {

struct WalkSlot {
  ActionCommand::Body::ActionType action;
  std::shared_ptr<Generator> generator;
  bool usesHead = false;
};

// The generators, one slot per action type they serve (FAST and WALK may share one).
std::vector<WalkSlot> makeWalkGenerators(const WalkConfig& config);

// Header-only so that this library does not depend on the generator tree's: any tree with a
// set(action, generator, usesHead) method (DistributedGenerator) takes them.
template <class Tree>
void addWalkGenerators(Tree& tree, const WalkConfig& config) {
  for (WalkSlot& s : makeWalkGenerators(config)) tree.set(s.action, std::move(s.generator), s.usesHead);
}

}  // namespace walk
