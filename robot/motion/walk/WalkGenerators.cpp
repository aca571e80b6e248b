#include "motion/walk/WalkGenerators.hpp"

#include "motion/walk/FastWalkGenerator.hpp"
#include "motion/walk/FallbackGenerator.hpp"
#include "motion/walk/KickGenerator.hpp"
#include "motion/walk/SlowWalkGenerator.hpp"

namespace walk {

using Body = ActionCommand::Body;

std::vector<WalkSlot> makeWalkGenerators(const WalkConfig& c) {
  std::vector<WalkSlot> out;
  auto fast = std::make_shared<FastWalkGenerator>(c.fast);
  out.push_back({Body::FAST, fast, false});
  // §6.7 SlowWalk, with the §6.10 kicks on power > 0.01; WALK is the walk motion.walk names.
  auto slow = std::make_shared<SlowWalkGenerator>(c.slow, c.fast.legBendDeg, c.kick);
  out.push_back({Body::SLOW, slow, false});
  if (c.walk == "Slow") out.push_back({Body::WALK, slow, false});
  else out.push_back({Body::WALK, fast, false});
  // §6.5: the Aldebaran walk runs inside NaoQi's ALMotion; without it, FastWalk stands in.
  out.push_back({Body::AL,
                 std::make_shared<FallbackGenerator>(
                     fast, "motion: AL walk requested but there is no ALMotion in this build; "
                           "walking with FastWalk instead"),
                 false});
  // §6.10 kicks: forward, sideways and backward, from the ball position, direction and power.
  out.push_back({Body::KICK, std::make_shared<KickGenerator>(c.kick), false});
  return out;
}

}  // namespace walk
