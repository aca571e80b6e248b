#include "gamecontroller/GameInfo.hpp"

#include <algorithm>
#include <cctype>
#include <string>

#include "gamecontroller/GameControlV18.hpp"
#include "gamecontroller/GameControlV7.hpp"

namespace gc {
namespace {

constexpr std::array<std::string_view, 6> kStates = {"INITIAL",  "READY",    "SET",
                                                     "PLAYING",  "FINISHED", "STANDBY"};
constexpr std::array<std::string_view, 4> kPhases = {"NORMAL", "PENALTYSHOOT", "OVERTIME",
                                                     "TIMEOUT"};
constexpr std::array<std::string_view, 10> kColours = {
    "BLUE", "RED", "YELLOW", "BLACK", "WHITE", "GREEN", "ORANGE", "PURPLE", "BROWN", "GRAY"};
constexpr std::array<std::string_view, 6> kSetPlays = {
    "NONE", "GOAL_KICK", "PUSHING_FREE_KICK", "CORNER_KICK", "KICK_IN", "PENALTY_KICK"};
constexpr std::array<std::string_view, 3> kKickoffs = {"US", "THEM", "DROPBALL"};
constexpr std::array<std::string_view, 3> kGoalColours = {"BLUE", "YELLOW", "NONE"};
constexpr std::array<std::string_view, 3> kSources = {"FALLBACK", "GAMECONTROLLER", "GAMECONTROLLER_LOST"};
// What the robot says (§3.1.1 speech) for each state.
constexpr std::array<std::string_view, 6> kSpokenStates = {"initial",  "ready",    "set",
                                                           "playing",  "finished", "standby"};

template <typename E, std::size_t N>
std::string_view lookup(const std::array<std::string_view, N>& names, E e, std::string_view unknown = "UNKNOWN") {
  const auto i = static_cast<std::size_t>(e);
  return i < N ? names[i] : unknown;
}

bool equalsNoCase(std::string_view a, std::string_view b) {
  return a.size() == b.size() &&
         std::equal(a.begin(), a.end(), b.begin(), [](char x, char y) {
           return std::toupper(static_cast<unsigned char>(x)) ==
                  std::toupper(static_cast<unsigned char>(y));
         });
}

template <typename E, std::size_t N>
std::optional<E> parse(const std::array<std::string_view, N>& names, std::string_view s) {
  for (std::size_t i = 0; i < N; ++i)
    if (equalsNoCase(names[i], s)) return static_cast<E>(i);
  return std::nullopt;
}

}  // namespace

std::string_view name(GameState s) { return lookup(kStates, s); }
std::string_view name(GamePhase p) { return lookup(kPhases, p); }
std::string_view name(TeamColour c) { return lookup(kColours, c); }
std::string_view name(SetPlay s) { return lookup(kSetPlays, s); }
std::string_view name(Kickoff k) { return lookup(kKickoffs, k); }
std::string_view name(GoalColour c) { return lookup(kGoalColours, c); }
std::string_view name(Source s) { return lookup(kSources, s); }

std::optional<GameState> gameStateFromName(std::string_view s) { return parse<GameState>(kStates, s); }
std::optional<GamePhase> gamePhaseFromName(std::string_view s) { return parse<GamePhase>(kPhases, s); }
std::optional<TeamColour> teamColourFromName(std::string_view s) {
  if (equalsNoCase(s, "GREY")) return TeamColour::Gray;
  return parse<TeamColour>(kColours, s);
}
std::optional<SetPlay> setPlayFromName(std::string_view s) { return parse<SetPlay>(kSetPlays, s); }

std::string_view penaltyName(int protocolVersion, std::uint16_t penalty) {
  if (protocolVersion == static_cast<int>(v7::kVersion)) return v7::penaltyName(penalty);
  if (protocolVersion == v18::kVersion && penalty <= 0xFF)
    return v18::penaltyName(static_cast<std::uint8_t>(penalty));
  return "UNKNOWN";
}

std::string_view spokenName(GameState s) { return lookup(kSpokenStates, s, "unknown state"); }

}  // namespace gc
