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

// How the GameController treats the return packets of v7 robots (issue 21). The official one
// of 2013 (GC2 1.1, the oldest public release) keeps, per slot (packet team index x player), the
// last message it had and acts only on a different one; the last message starts at 0, the code
// of MAN_PENALISE, and stays with the slot when the teams swap slots at half time.
struct ReturnSlots {
  std::array<std::array<std::uint32_t, kMaxPlayers>, 2> lastMessage{};
  std::array<std::array<double, kMaxPlayers>, 2> lastHeardS{};  // game time; < 0 never
  ReturnSlots() {
    for (auto& t : lastHeardS) t.fill(-1);
  }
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
  // v7 goal colours as the 2013 GameController's defaults send them: YELLOW for both teams.
  // Off: the blue team's goal is blue, the red team's yellow.
  bool bothGoalsYellow = false;
  double elapsedS = 0;  // time advanced so far (return packets are stamped with it)
  // v7 drop-in: the team (number) that last put the ball out, and when (elapsedS); -1 none.
  int dropInTeam = -1;
  double lastDropInS = -1;
  ReturnSlots returns;

  GameModel();
  TeamModel* team(int number);
  const TeamModel* team(int number) const;

  // Time passes: the half's clock runs while PLAYING; timed penalties count down in every
  // state and end by themselves, as the GameController's do.
  void advance(double seconds);

  // The packet of `version` (7 or 18); a v18 packet advances packetNumber.
  std::vector<std::uint8_t> encode(int version);

  // A return packet from a robot, as the GameController of `version` treats it: v7 manual
  // penalise/unpenalise act on the game when they differ from the slot's last message (see
  // ReturnSlots); v18 status packets change nothing. Every valid one marks its robot online.
  // Returns a JSON description, or nothing if the bytes are not a valid return packet.
  std::optional<std::string> applyReturn(std::span<const std::uint8_t> bytes, int version);
  // The robot sent a return packet within the last 2 s (the GameController shows it online).
  bool online(int teamNumber, int player) const;
  // Half time: the 2013 GameController swaps the teams' slots in its packets.
  void swapSlots() { std::swap(teams[0], teams[1]); }
};

}  // namespace gcsim
