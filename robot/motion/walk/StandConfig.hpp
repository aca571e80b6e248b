// The stand moves' settings (StandGenerator.hpp; §6.3.1, §6.11), keys motion.stand.*,
// motion.initial.* and motion.pickup.* (motion/walk/WalkConfig.cpp's table): how long a move to
// the STAND pose takes at least, the fraction of each joint's maximum velocity it may use and the
// stiffness it holds. Plain data, defaults here.
#pragma once

namespace walk {

struct StandConfig {
  // STAND: from wherever the joints are.
  float standMinMs = 500, standSpeed = 0.5f, standStiffness = 1.0f;
  // INITIAL, right after stiffening: slow, so no joint is slammed (§6.3.2).
  float initialMinMs = 1500, initialSpeed = 0.15f, initialStiffness = 1.0f;
  // REF_PICKUP: the same pose at low stiffness (§6.8.1 step 17).
  float pickupMinMs = 500, pickupSpeed = 0.3f, pickupStiffness = 0.3f;
};

}  // namespace walk
