// Remote control from the keyboard (§3.4.3): keys set a target walk, the speed ramps towards it
// ("the robot speed was calibrated to increase gradually") and the command is sent again and
// again while it lasts ("the commands needed to be continually sent"): a robot that stops
// hearing them stops. Keys are plain characters here (Qt's key codes for letters and space are
// their upper-case ASCII), so the mapping is tested without a display.
//   W / S  forward / backward     A / D  step left / right     Q / E  turn left / right
//   K      kick (once)            Space  stop (all targets 0)   R      toggle remote control
#pragma once

#include <nlohmann/json.hpp>
#include <string>

namespace offnao::tool {

// In the ActionCommand's walk units (forward and left in mm, turn in rad), inside what the
// robot's remote parser accepts (robot/transmitter: at most 300 mm and 1.5 rad).
struct WalkLimits {
  float forwardMm = 240, leftMm = 120, turnRad = 1.0f;  // targets while a key is held
  float accelMmS = 300, turnAccelRadS = 1.5f;          // the gradual increase (§3.4.3), per second
  int holdMs = 500;                                   // the robot keeps a command this long
};

class RemoteControl {
 public:
  explicit RemoteControl(WalkLimits limits = {}) : limits_(limits) {}
  // true if the key means something here (the window then does not pass it on).
  bool keyDown(int key);
  bool keyUp(int key);
  // Moves the speeds towards their targets over dtS seconds.
  void tick(float dtS);
  bool enabled() const { return enabled_; }
  float forward() const { return forward_; }
  float left() const { return left_; }
  float turn() const { return turn_; }
  // The "remote" command's args (robot/transmitter's protocol): {"body": "walk", "forward",
  // "left", "turn", "timeoutMs"} while moving, {"body": "stand", ...} while no key is held,
  // {"body": "kick"} once for K, {"body": "release"} once after R turns it off (give the robot
  // back to its behaviour); nothing (null) while off.
  nlohmann::json command();
  // A human-readable line for the status bar.
  std::string describe() const;

 private:
  WalkLimits limits_;
  bool enabled_ = false, kick_ = false, release_ = false;
  int fwdKeys_ = 0, leftKeys_ = 0, turnKeys_ = 0;  // +1 / -1 while held
  float forward_ = 0, left_ = 0, turn_ = 0;
};

}  // namespace offnao::tool
