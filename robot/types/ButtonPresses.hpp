// Chest-button gestures that libagent did not consume and passes on to runswift (§6.13:
// libagent and runswift never both act on the same click count). Used, for example, for
// the GameController's manual penalise/unpenalise.
//
// In a TouchFrame, chestClicks is the newest gesture completed since the previous read (0 if
// none) and `gestures` how many completed (more than 1 only if Motion missed frames). On the
// blackboard (written by Motion) chestClicks is the newest gesture and `gestures` counts them
// since start, so a thread that polls slower than Motion's 100 Hz still sees every gesture.
#pragma once

#include <cstdint>

struct ButtonPresses {
  std::uint8_t chestClicks = 0;  // clicks of the (newest) completed multi-click
  std::uint32_t gestures = 0;    // completed gestures: since the last read / so far
};
