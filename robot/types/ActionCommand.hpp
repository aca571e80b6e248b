// The behaviour -> motion interface (§6.3.1): what the body, head and LEDs should do.
// Walk and kick share one parameterisation (Appendix A.3/A.4): for a walk, forward/left/turn
// are the step of the swing foot; for a kick, forward/left give the ball position relative to
// the robot, turn the direction to kick it, and power 0..1 its strength.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string_view>

namespace ActionCommand {

struct Body {
  enum ActionType : std::uint8_t {
    NONE,
    STAND,
    WALK,  // the configured walk (motion.walk)
    SLOW,
    FAST,
    AL,    // Aldebaran's walk (§6.5); needs NaoQi's ALMotion
    KICK,
    GETUP_FRONT,
    GETUP_BACK,
    INITIAL,
    DEAD,
    REF_PICKUP,
    GOALIE_SIT,
    NUMBER_OF_ACTION_TYPES
  };
  ActionType actionType = NONE;
  std::int32_t forward = 0;  // mm (walk: per step; kick: ball position)
  std::int32_t left = 0;     // mm
  float turn = 0;            // rad, anticlockwise positive
  float power = 1.0f;        // 0..1
};

// §6.3.3: an action of higher priority interrupts the running one at once (a get-up kills a
// walk); between equal priorities the running action is asked to stop first.
int priority(Body::ActionType t);
std::string_view name(Body::ActionType t);
std::optional<Body::ActionType> actionTypeFromName(std::string_view name);

struct Head {
  float yaw = 0;          // rad
  float pitch = 0;        // rad
  float yawSpeed = 1.0f;  // fraction of the joint's maximum speed, 0..1
  float pitchSpeed = 1.0f;
  bool isRelative = false;  // add to the current angles instead of replacing them
};

// RGB is on/off per channel: 7 colours and off (§6.3.1).
struct Rgb {
  bool red = false, green = false, blue = false;
  friend bool operator==(const Rgb&, const Rgb&) = default;
};

struct LED {
  std::uint16_t leftEar = 0x3FF;  // 10 bits, bit i = segment i
  std::uint16_t rightEar = 0x3FF;
  Rgb leftEye{}, rightEye{}, chestButton{}, leftFoot{}, rightFoot{};
};

struct All {
  Body body{};
  Head head{};
  LED leds{};
};

}  // namespace ActionCommand
