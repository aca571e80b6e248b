#include "RemoteControl.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace offnao::tool {

namespace {
int upper(int key) { return key >= 'a' && key <= 'z' ? key - 'a' + 'A' : key; }
float approach(float v, float target, float maxStep) {
  return v < target ? std::min(target, v + maxStep) : std::max(target, v - maxStep);
}
}  // namespace

bool RemoteControl::keyDown(int key) {
  switch (upper(key)) {
    case 'W': fwdKeys_ = +1; return true;
    case 'S': fwdKeys_ = -1; return true;
    case 'A': leftKeys_ = +1; return true;
    case 'D': leftKeys_ = -1; return true;
    case 'Q': turnKeys_ = +1; return true;
    case 'E': turnKeys_ = -1; return true;
    case 'K': kick_ = true; return true;
    case ' ':
      fwdKeys_ = leftKeys_ = turnKeys_ = 0;
      forward_ = left_ = turn_ = 0;  // a stop is at once, not ramped
      return true;
    case 'R':
      enabled_ = !enabled_;
      release_ = !enabled_;
      if (!enabled_) fwdKeys_ = leftKeys_ = turnKeys_ = 0, forward_ = left_ = turn_ = 0;
      return true;
    default: return false;
  }
}

bool RemoteControl::keyUp(int key) {
  switch (upper(key)) {
    case 'W': case 'S': fwdKeys_ = 0; return true;
    case 'A': case 'D': leftKeys_ = 0; return true;
    case 'Q': case 'E': turnKeys_ = 0; return true;
    case 'K': case ' ': case 'R': return true;
    default: return false;
  }
}

void RemoteControl::tick(float dtS) {
  if (!(dtS > 0)) return;
  forward_ = approach(forward_, static_cast<float>(fwdKeys_) * limits_.forwardMm, limits_.accelMmS * dtS);
  left_ = approach(left_, static_cast<float>(leftKeys_) * limits_.leftMm, limits_.accelMmS * dtS);
  turn_ = approach(turn_, static_cast<float>(turnKeys_) * limits_.turnRad, limits_.turnAccelRadS * dtS);
}

nlohmann::json RemoteControl::command() {
  if (!enabled_) {
    if (!release_) return nullptr;
    release_ = false;
    return {{"body", "release"}};
  }
  if (kick_) {
    kick_ = false;
    return {{"body", "kick"}, {"timeoutMs", limits_.holdMs}};
  }
  if (forward_ == 0 && left_ == 0 && turn_ == 0) return {{"body", "stand"}, {"timeoutMs", limits_.holdMs}};
  return {{"body", "walk"}, {"forward", std::lround(forward_)}, {"left", std::lround(left_)},
          {"turn", turn_}, {"timeoutMs", limits_.holdMs}};
}

std::string RemoteControl::describe() const {
  char b[128];
  std::snprintf(b, sizeof b, "remote %s: forward %.0f mm, left %.0f mm, turn %.2f rad",
                enabled_ ? "on" : "off", static_cast<double>(forward_), static_cast<double>(left_),
                static_cast<double>(turn_));
  return b;
}

}  // namespace offnao::tool
