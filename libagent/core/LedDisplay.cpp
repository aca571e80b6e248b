#include "core/LedDisplay.hpp"

#include <algorithm>
#include <cmath>

namespace libagent {

namespace {
using namespace body::LEDs;

void setRgb(const ActionCommand::Rgb& c, std::size_t redChannel, LedArray& out) {
  out[redChannel] = c.red ? 1.0f : 0.0f;
  out[redChannel + 1] = c.green ? 1.0f : 0.0f;
  out[redChannel + 2] = c.blue ? 1.0f : 0.0f;
}

// The eyes are 8 segments x (R, G, B) laid out colour-major (body.hpp).
void setEye(const ActionCommand::Rgb& c, std::size_t red0, LedArray& out) {
  for (std::size_t i = 0; i < EYE_SEGMENTS; ++i) {
    out[red0 + i] = c.red ? 1.0f : 0.0f;
    out[red0 + EYE_SEGMENTS + i] = c.green ? 1.0f : 0.0f;
    out[red0 + 2 * EYE_SEGMENTS + i] = c.blue ? 1.0f : 0.0f;
  }
}
}  // namespace

void fromCommand(const ActionCommand::LED& leds, LedArray& out) {
  for (std::size_t i = 0; i < EAR_SEGMENTS; ++i) {
    out[LeftEar0 + i] = (leds.leftEar >> i) & 1u ? 1.0f : 0.0f;
    out[RightEar0 + i] = (leds.rightEar >> i) & 1u ? 1.0f : 0.0f;
  }
  setEye(leds.leftEye, LeftEyeRed0, out);
  setEye(leds.rightEye, RightEyeRed0, out);
  setRgb(leds.chestButton, ChestRed, out);
  setRgb(leds.leftFoot, LeftFootRed, out);
  setRgb(leds.rightFoot, RightFootRed, out);
}

int batterySegments(float charge) {
  if (std::isnan(charge)) return 0;
  return static_cast<int>(std::lround(std::clamp(charge, 0.0f, 1.0f) * 10.0f));
}

void showBattery(float charge, LedArray& out) {
  const int lit = batterySegments(charge);
  for (std::size_t i = 0; i < EAR_SEGMENTS; ++i) {
    const float v = static_cast<int>(i) < lit ? 1.0f : 0.0f;
    out[LeftEar0 + i] = v;
    out[RightEar0 + i] = v;
  }
}

void showMode(AgentMode mode, std::uint64_t cycle, LedArray& out) {
  ActionCommand::Rgb c;
  switch (mode) {
    case AgentMode::Runswift:
      return;  // runswift's own chest colour
    case AgentMode::NoContact:
      c.red = true;
      break;
    case AgentMode::SafetySit:
      c.red = (cycle / 25) % 2 == 0;  // 2 Hz at 100 Hz cycles
      break;
    case AgentMode::Limp:
      c.green = (cycle / 50) % 2 == 0;  // 1 Hz
      break;
  }
  setRgb(c, ChestRed, out);
}

void showHeadLimp(LedArray& out) {
  // Segment 0 (0 deg) is the top of each eye.
  for (std::size_t eye : {LeftEyeRed0, RightEyeRed0}) {
    out[eye] = 1.0f;                     // red
    out[eye + EYE_SEGMENTS] = 0.0f;      // green
    out[eye + 2 * EYE_SEGMENTS] = 0.0f;  // blue
  }
}

}  // namespace libagent
