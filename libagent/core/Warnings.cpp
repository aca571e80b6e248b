#include "core/Warnings.hpp"

#include <cctype>
#include <cmath>
#include <string>
#include <utility>

namespace libagent {

bool Hysteresis::update(float v) {
  if (std::isnan(v)) return false;
  const bool beyond = above_ ? v > threshold_ : v < threshold_;
  const bool rearm = above_ ? v < threshold_ - hysteresis_ : v > threshold_ + hysteresis_;
  if (armed_ && beyond) {
    armed_ = false;
    return true;
  }
  if (!armed_ && rearm) armed_ = true;
  return false;
}

namespace {
template <std::size_t... I>
std::array<Hysteresis, sizeof...(I)> makeJoints(float t, float h, std::index_sequence<I...>) {
  return {((void)I, Hysteresis(t, h, true))...};
}
}  // namespace

HotJoints::HotJoints(float thresholdC, float hysteresisC)
    : joints_(makeJoints(thresholdC, hysteresisC, std::make_index_sequence<body::Joints::NUM>())) {}

std::string spokenJointName(std::size_t joint) {
  const std::string_view n = body::Joints::names[joint];
  std::string out;
  std::size_t i = 0;
  if (n.size() > 1 && (n[0] == 'L' || n[0] == 'R') && std::isupper(static_cast<unsigned char>(n[1]))) {
    out = n[0] == 'L' ? "left" : "right";
    i = 1;
  }
  for (; i < n.size(); ++i) {
    const char c = n[i];
    if (std::isupper(static_cast<unsigned char>(c))) {
      if (!out.empty()) out += ' ';
      out += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    } else {
      out += c;
    }
  }
  return out;
}

}  // namespace libagent
