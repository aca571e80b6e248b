// Chest-button gestures that libagent did not consume and passes on to runswift (§6.13:
// libagent and runswift never both act on the same click count). Used, for example, for
// the GameController's manual penalise/unpenalise.
#pragma once

#include <cstdint>

struct ButtonPresses {
  std::uint8_t chestClicks = 0;  // a completed multi-click, 0 if none this cycle
};
