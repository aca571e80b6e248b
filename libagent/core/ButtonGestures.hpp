// Chest-button gestures (§6.13, digest §1.3.2). A "click" is a burst of taps: every press adds
// one, and the click ends when the button has been released for more than the click interval
// (180 ms = 18 cycles, [C] MAX_CLICK_INTERVAL). Holding the button longer than the hold time
// (3 s = 300 cycles) is a gesture of its own; the taps of that burst are then not a click.
// A foot bumper pressed at any time during the gesture is its modifier, like Shift (§6.13).
#pragma once

#include <cstdint>

namespace libagent {

struct Gesture {
  enum Kind : std::uint8_t { None, Click, Hold } kind = None;
  std::uint8_t clicks = 0;  // Click: the number of taps (saturates at 255)
  bool bumper = false;      // a foot bumper was pressed during the gesture
};

class ButtonGestures {
 public:
  ButtonGestures(int clickIntervalCycles, int holdCycles)
      : interval_(clickIntervalCycles), hold_(holdCycles) {}

  // One DCM cycle: chest pressed?, any foot bumper pressed? Returns the gesture this cycle
  // completes, if any.
  Gesture update(bool chestPressed, bool bumperPressed);

  bool inGesture() const { return presses_ > 0; }

 private:
  int interval_, hold_;
  bool wasPressed_ = false;
  int presses_ = 0;
  int heldCycles_ = 0;
  int releasedCycles_ = 0;
  bool bumper_ = false;
  bool holdFired_ = false;
};

}  // namespace libagent
