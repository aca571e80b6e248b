#include "types/ActionCommand.hpp"

namespace ActionCommand {

namespace {
constexpr std::array<std::string_view, Body::NUMBER_OF_ACTION_TYPES> kNames = {
    "NONE",        "STAND",      "WALK",    "SLOW", "FAST",       "AL",        "KICK",
    "GETUP_FRONT", "GETUP_BACK", "INITIAL", "DEAD", "REF_PICKUP", "GOALIE_SIT"};
}

int priority(Body::ActionType t) {
  switch (t) {
    case Body::DEAD:  // going limp is the safe state: nothing may delay it
      return 3;
    case Body::GETUP_FRONT:
    case Body::GETUP_BACK:
    case Body::REF_PICKUP:  // lifted: stop the walk now, don't finish the step in the air
      return 2;
    case Body::INITIAL:  // forced when stiffness has just been enabled (§6.3.2)
      return 1;
    default:
      return 0;
  }
}

std::string_view name(Body::ActionType t) {
  return t < Body::NUMBER_OF_ACTION_TYPES ? kNames[t] : std::string_view("INVALID");
}

std::optional<Body::ActionType> actionTypeFromName(std::string_view n) {
  for (std::size_t i = 0; i < kNames.size(); ++i)
    if (kNames[i] == n) return static_cast<Body::ActionType>(i);
  return std::nullopt;
}

}  // namespace ActionCommand
