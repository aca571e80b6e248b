// What the GameController says, from our team's point of view, whichever protocol version
// carried it: the blackboard section behaviour reads (§3.4.1: "acted upon at the Behaviour
// level"). Plain data; the names of every enumerator are in GameInfo.cpp.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string_view>

#include "gamecontroller/Rejection.hpp"

namespace gc {

enum class GameState : std::uint8_t { Initial, Ready, Set, Playing, Finished, Standby };
// v7's secondaryState and v18's gamePhase (v7 has no Timeout).
enum class GamePhase : std::uint8_t { Normal, PenaltyShoot, Overtime, Timeout };
enum class Kickoff : std::uint8_t { Us, Them, DropBall };
// v7 knows Blue and Red only; v18 numbers all ten the same way (BLUE 0, RED 1, ...).
enum class TeamColour : std::uint8_t {
  Blue, Red, Yellow, Black, White, Green, Orange, Purple, Brown, Gray
};
// v7 sends the colour of each team's goal; today's goals are all white (None).
enum class GoalColour : std::uint8_t { Blue, Yellow, None };
// v18 set plays (v7 has none).
enum class SetPlay : std::uint8_t {
  None, GoalKick, PushingFreeKick, CornerKick, KickIn, PenaltyKick
};
enum class Source : std::uint8_t {
  Fallback,            // no GameController heard yet (or gamecontroller.connect=false)
  GameController,      // the latched GameController, heard within gamecontroller.timeout
  GameControllerLost,  // the last GameController state, kept after it fell silent
};

struct GameInfo {
  Source source = Source::Fallback;
  int protocolVersion = 7;

  GameState state = GameState::Initial;
  GamePhase phase = GamePhase::Normal;
  SetPlay setPlay = SetPlay::None;
  bool setPlayOurs = false;  // the team taking the set play is ours
  bool firstHalf = true;
  Kickoff kickoff = Kickoff::Them;
  std::int32_t secsRemaining = 600;   // in the half
  std::int32_t secondaryTime = 0;     // v18 only
  std::uint8_t playersPerTeam = 0;
  std::uint8_t packetNumber = 0;      // v18 only

  std::uint8_t ourTeam = 0;
  std::uint8_t opponentTeam = 0;
  TeamColour ourColour = TeamColour::Blue;
  TeamColour opponentColour = TeamColour::Red;
  GoalColour ourGoalColour = GoalColour::None;  // v7: as the GameController sends our TeamInfo's
  std::uint8_t ourScore = 0;
  std::uint8_t opponentScore = 0;
  std::uint8_t goalkeeper = 0;       // v18: our goalkeeper's player number, 0 unknown
  std::uint16_t messageBudget = 0;   // v18: team messages we may still send

  // Our own player. penalty is the raw code of protocolVersion (see penaltyName()).
  bool penalised = false;
  std::uint16_t penalty = 0;
  std::uint16_t secsTillUnpenalised = 0;
  // A chest-button request sent to a v7 GameController and not yet confirmed by its packets
  // (issue 21): "waiting for the GameController". penalised above stays what the
  // GameController says; behaviour stands still while a penalise request waits.
  bool manualRequestPending = false;
  bool manualRequestPenalise = false;  // what the pending request asks for

  // Diagnostics (Off-Nao, tests): the latched GameController and what was dropped.
  std::uint32_t gameControllerAddress = 0;  // IPv4, host order; 0 = none
  std::int64_t lastPacketUs = 0;            // the last accepted packet, on the injected clock (utils/Clock.hpp)
  std::uint64_t accepted = 0;
  std::array<std::uint64_t, kRejectionCount> dropped{};
  std::uint64_t returnsSent = 0;

  std::uint64_t droppedCount(Rejection r) const { return dropped[static_cast<std::size_t>(r)]; }
};

std::string_view name(GameState s);
std::string_view name(GamePhase p);
std::string_view name(Kickoff k);
std::string_view name(TeamColour c);
std::string_view name(GoalColour c);
std::string_view name(SetPlay s);
std::string_view name(Source s);

// Case-insensitive parse of the names above (config and game scripts).
std::optional<GameState> gameStateFromName(std::string_view s);
std::optional<GamePhase> gamePhaseFromName(std::string_view s);
std::optional<TeamColour> teamColourFromName(std::string_view s);
std::optional<SetPlay> setPlayFromName(std::string_view s);

// The name of a raw penalty code of the given protocol version.
std::string_view penaltyName(int protocolVersion, std::uint16_t penalty);

// What a spoken announcement of the state says ("playing", "penalised", ...).
std::string_view spokenName(GameState s);

}  // namespace gc
