#include "motion/walk/WalkGenerators.hpp"

#include "motion/walk/FastWalkGenerator.hpp"
#include "motion/walk/FallbackGenerator.hpp"

namespace walk {

using Body = ActionCommand::Body;

std::vector<WalkSlot> makeWalkGenerators(const WalkConfig& c) {
  std::vector<WalkSlot> out;
  auto fast = std::make_shared<FastWalkGenerator>(c.fast);
  out.push_back({Body::FAST, fast, false});
  out.push_back({Body::WALK, fast, false});
  // §6.5: the Aldebaran walk runs inside NaoQi's ALMotion; without it, FastWalk stands in.
  out.push_back({Body::AL,
                 std::make_shared<FallbackGenerator>(
                     fast, "motion: AL walk requested but there is no ALMotion in this build; "
                           "walking with FastWalk instead"),
                 false});
  return out;
}

}  // namespace walk
