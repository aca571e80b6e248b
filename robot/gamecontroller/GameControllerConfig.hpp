// Configuration of the GameController receiver: the 2010 keys (digest §3.3, the fallback game
// used when no GameController is heard) plus the protocol version, ports and timeouts.
#pragma once

#include <boost/program_options.hpp>
#include <cstdint>
#include <string>
#include <utility>

#include "gamecontroller/GameInfo.hpp"
#include "utils/time.hpp"

namespace gc {

struct GameControllerConfig {
  // gamecontroller.connect: listen for a GameController at all.
  bool connect = true;
  int version = 7;                       // 7 (2010) or 18 (today's GameController)
  std::string bindAddress = "0.0.0.0";
  // network.field: the robot is on the field network. Off (every workstation run), packets
  // from outside 127.0.0.0/8 are dropped (OffHost) and nothing is sent beyond loopback.
  bool fieldNetwork = false;
  // gamecontroller.accept "a.b.c.d[/n]": the GameController protocol has no authentication and
  // the first GameController heard is latched on (issue 20: a fake one at 2 Hz kept a robot
  // PLAYING), so a venue can name the address or subnet its GameController sends from. Default
  // 0.0.0.0/0, every address, as the rules expect.
  std::uint32_t acceptAddress = 0, acceptMask = 0;  // host order
  std::uint16_t port = 3838;             // RoboCupGameControlData broadcasts
  std::uint16_t returnPort = 0;          // 0: the version's own (v7 3838, v18 3939)
  std::uint8_t teamNumber = 19;          // player.team (digest §3.2: 19)
  std::uint8_t playerNumber = 2;         // player.number
  // Silence after which the GameController counts as lost and the latch is released.
  rstime::Microseconds timeoutUs = 3'000'000;
  // How long a chest-button request overrides the GameController before it must confirm it.
  rstime::Microseconds manualHoldUs = 2'000'000;
  // Return packets while a GameController is heard (issue 21): v7 ALIVE (the robot-side
  // library of the GameController sends it every 500 ms), v18 status packets; 0: none.
  double statusRateHz = 2.0;
  int penaliseClicks = 1;                // chest clicks that mean penalise/unpenalise

  // The game used when no GameController is heard (digest §3.3, all [C] defaults).
  GameState state = GameState::Initial;
  GamePhase secondaryState = GamePhase::Normal;
  TeamColour ourColour = TeamColour::Blue;
  std::uint8_t opponentTeam = 1;
  std::uint8_t ourScore = 0;
  std::uint8_t opponentScore = 0;
  bool firstHalf = true;
  TeamColour kickoffTeam = TeamColour::Red;
  // gamecontroller.ourgoal: the goal we defend in the first half when a v7 packet does not say
  // (both teams' goal colours equal, as the 2013 GameController's defaults send). Auto: the
  // blue team defends the blue goal (the pairing the project's GameController sends). Teams
  // change ends at half time (report App. A), so the second half swaps it.
  enum class OurGoal : std::uint8_t { Auto, Blue, Yellow };
  OurGoal ourGoal = OurGoal::Auto;
  std::int32_t secsRemaining = 600;

  std::uint16_t effectiveReturnPort() const;
};

// gamecontroller.* keys, each with its default and help.
void addGameControllerOptions(boost::program_options::options_description& options);
// Reads them (and player.team / player.number when present). Throws std::invalid_argument
// naming the key for a bad value (unknown state, version 9, port 0, ...).
GameControllerConfig gameControllerConfig(const boost::program_options::variables_map& vm);
// Checks a config built in code (tests, tools); throws std::invalid_argument naming the field.
void validate(const GameControllerConfig& c);

// "a.b.c.d" or "a.b.c.d/n" -> {address, mask}; throws std::invalid_argument naming `key`.
std::pair<std::uint32_t, std::uint32_t> parseSubnet(const std::string& text, const std::string& key);

// The fallback game of a config, from our team's point of view.
GameInfo fallbackGameInfo(const GameControllerConfig& c);

// The goal colour we defend in a v7 game whose packet did not say (see OurGoal).
GoalColour configuredGoalColour(const GameControllerConfig& c, TeamColour ourColour, bool firstHalf);

}  // namespace gc
