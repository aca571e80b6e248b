// The game the project's own GameController sender plays (for simulated matches and tests): both
// teams, the clock, penalties, and its encoding as a v7 or v18 RoboCupGameControlData packet.
// Return packets from robots act on it as the GameController of their version would.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "gamecontroller/GameInfo.hpp"

namespace gcsim {

inline constexpr std::size_t kMaxPlayers = 20;

struct PlayerModel {
  std::uint16_t penalty = 0;
  double secsTillUnpenalised = 0;  // counting down while it is > 0
  bool timed = false;              // false: penalised until an unpenalise
};

struct TeamModel {
  std::uint8_t number = 0;
  gc::TeamColour colour = gc::TeamColour::Blue;
  std::uint8_t score = 0;
  std::uint8_t goalkeeper = 1;
  std::uint8_t penaltyShot = 0;
  std::uint16_t singleShots = 0;
  std::uint16_t messageBudget = 1200;
  std::array<PlayerModel, kMaxPlayers> players{};
};

struct GameModel {
  gc::GameState state = gc::GameState::Initial;
  gc::GamePhase phase = gc::GamePhase::Normal;
  gc::SetPlay setPlay = gc::SetPlay::None;
  bool firstHalf = true;
  int kickingTeam = -1;  // a team number, or -1 for a drop ball
  double secsRemaining = 600;
  double secondaryTime = 0;
  std::uint8_t playersPerTeam = 3;
  std::uint8_t packetNumber = 0;
  std::array<TeamModel, 2> teams{};

  GameModel();
  TeamModel* team(int number);
  const TeamModel* team(int number) const;

  // Time passes: the half's clock runs while PLAYING; timed penalties count down in every
  // state and end by themselves, as the GameController's do.
  void advance(double seconds);

  // The packet of `version` (7 or 18); a v18 packet advances packetNumber.
  std::vector<std::uint8_t> encode(int version);

  // A return packet from a robot, as the GameController of `version` treats it: v7 manual
  // penalise/unpenalise act on the game; v18 status packets change nothing. Returns a JSON
  // description, or nothing if the bytes are not a valid return packet of that version.
  std::optional<std::string> applyReturn(std::span<const std::uint8_t> bytes, int version);
};

}  // namespace gcsim
