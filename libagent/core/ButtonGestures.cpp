#include "core/ButtonGestures.hpp"

namespace libagent {

Gesture ButtonGestures::update(bool chestPressed, bool bumperPressed) {
  Gesture out;
  if (chestPressed) {
    if (!wasPressed_) {
      ++presses_;
      heldCycles_ = 0;
    }
    ++heldCycles_;
    releasedCycles_ = 0;
    bumper_ = bumper_ || bumperPressed;
    // "longer than 3 s": fires once, on the cycle the hold exceeds holdCycles.
    if (heldCycles_ == hold_ + 1 && !holdFired_) {
      holdFired_ = true;
      out.kind = Gesture::Hold;
      out.bumper = bumper_;
    }
  } else if (presses_ > 0) {
    bumper_ = bumper_ || bumperPressed;
    // §6.13: the click ends once the release "exceeds 180 ms".
    if (++releasedCycles_ > interval_) {
      if (!holdFired_) {
        out.kind = Gesture::Click;
        out.clicks = static_cast<std::uint8_t>(presses_ > 255 ? 255 : presses_);
        out.bumper = bumper_;
      }
      presses_ = 0;
      heldCycles_ = 0;
      releasedCycles_ = 0;
      bumper_ = false;
      holdFired_ = false;
    }
  }
  wasPressed_ = chestPressed;
  return out;
}

}  // namespace libagent
