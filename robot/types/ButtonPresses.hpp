// Chest-button gestures that libagent did not consume and passes on to runswift (§6.13:
// libagent and runswift never both act on the same click count). Used, for example, for
// the GameController's manual penalise/unpenalise.
//
// In a TouchFrame, chestClicks is the gesture completed on that cycle (0 if none). On the
// blackboard (written by Motion) it is the newest gesture, and `gestures` counts them since
// start, so a thread that polls slower than Motion's 100 Hz still sees every gesture once.
#pragma once

#include <cstdint>

struct ButtonPresses {
  std::uint8_t chestClicks = 0;  // clicks of the (newest) completed multi-click
  std::uint32_t gestures = 0;    // completed gestures so far (blackboard only)
};
