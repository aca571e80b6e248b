#include "gamecontroller/GameInterpreter.hpp"

#include <algorithm>

namespace gc {

namespace {

// What both versions say alike: which of the two teams is ours, the state, the half, the team
// numbers and scores, and our robot's penalty (penaltyNone: its "not penalised" code).
// `specific(g, ours, theirs)` adds what only that version says (kick-off, colours, phase, ...).
template <typename Data, typename Penalty, typename Specific>
ParsedGame interpretWith(const Data& d, std::uint8_t ourTeam, std::uint8_t ourPlayer, Penalty penaltyNone,
                         Specific specific) {
  int us = -1;
  for (int i = 0; i < 2; ++i)
    if (d.teams[static_cast<std::size_t>(i)].teamNumber == ourTeam) us = i;
  if (us < 0) return Rejection::NotOurTeam;
  const auto& ours = d.teams[static_cast<std::size_t>(us)];
  const auto& theirs = d.teams[static_cast<std::size_t>(1 - us)];

  GameInfo g;
  g.source = Source::GameController;
  g.state = static_cast<GameState>(d.state);
  g.firstHalf = d.firstHalf != 0;
  g.playersPerTeam = d.playersPerTeam;
  g.ourTeam = ours.teamNumber;
  g.opponentTeam = theirs.teamNumber;
  g.ourScore = ours.score;
  g.opponentScore = theirs.score;
  if (ourPlayer >= 1 && ourPlayer <= ours.players.size()) {
    const auto& me = ours.players[ourPlayer - 1u];
    g.penalty = me.penalty;
    g.secsTillUnpenalised = me.secsTillUnpenalised;
    g.penalised = me.penalty != penaltyNone;  // v18: SUBSTITUTE too, it must not play
  }
  specific(g, ours, theirs);
  return g;
}

}  // namespace

ParsedGame interpret(const v7::ControlData& d, std::uint8_t ourTeam, std::uint8_t ourPlayer) {
  return interpretWith(d, ourTeam, ourPlayer, v7::kPenaltyNone,
                       [&](GameInfo& g, const v7::TeamInfo& ours, const v7::TeamInfo& theirs) {
    g.protocolVersion = static_cast<int>(v7::kVersion);
    g.phase = static_cast<GamePhase>(d.secondaryState);
    // v7 names the kick-off team by colour.
    g.kickoff = d.kickOffTeam == v7::kDropBall      ? Kickoff::DropBall
                : d.kickOffTeam == ours.teamColour ? Kickoff::Us
                                                   : Kickoff::Them;
    g.secsRemaining = static_cast<std::int32_t>(std::min<std::uint32_t>(d.secsRemaining, 0x7FFFFFFF));
    g.ourColour = static_cast<TeamColour>(ours.teamColour);
    g.opponentColour = static_cast<TeamColour>(theirs.teamColour);
    // Issue 21: the 2013 GameController (GC2 1.1) sends YELLOW for both teams unless the
    // operator sets the goals; a packet whose two goal colours are equal says nothing about
    // which goal is ours (None), and GameControllerCore decides it from gamecontroller.ourgoal.
    if (ours.goalColour != theirs.goalColour)
      g.ourGoalColour = ours.goalColour == v7::kGoalYellow ? GoalColour::Yellow : GoalColour::Blue;
    else
      g.ourGoalColour = GoalColour::None;
  });
}

ParsedGame interpret(const v18::ControlData& d, std::uint8_t ourTeam, std::uint8_t ourPlayer) {
  return interpretWith(d, ourTeam, ourPlayer, v18::kPenaltyNone,
                       [&](GameInfo& g, const v18::TeamInfo& ours, const v18::TeamInfo& theirs) {
    g.protocolVersion = v18::kVersion;
    g.packetNumber = d.packetNumber;
    g.phase = static_cast<GamePhase>(d.gamePhase);
    g.setPlay = static_cast<SetPlay>(d.setPlay);
    g.setPlayOurs = g.setPlay != SetPlay::None && d.kickingTeam == ourTeam;
    // v18 names the kicking team by number; any other number is nobody's kick-off.
    g.kickoff = d.kickingTeam == ours.teamNumber     ? Kickoff::Us
                : d.kickingTeam == theirs.teamNumber ? Kickoff::Them
                                                     : Kickoff::DropBall;
    g.secsRemaining = d.secsRemaining;
    g.secondaryTime = d.secondaryTime;
    g.ourColour = static_cast<TeamColour>(ours.fieldPlayerColour);
    g.opponentColour = static_cast<TeamColour>(theirs.fieldPlayerColour);
    g.ourGoalColour = GoalColour::None;
    g.goalkeeper = ours.goalkeeper;
    g.messageBudget = ours.messageBudget;
  });
}

ParsedGame parseGamePacket(int version, std::span<const std::uint8_t> bytes, std::uint8_t ourTeam,
                           std::uint8_t ourPlayer) {
  if (version == static_cast<int>(v7::kVersion)) {
    auto d = v7::decode(bytes);
    if (!d) return d.rejection();
    return interpret(*d, ourTeam, ourPlayer);
  }
  auto d = v18::decode(bytes);
  if (!d) return d.rejection();
  return interpret(*d, ourTeam, ourPlayer);
}

int sniffVersion(std::span<const std::uint8_t> bytes) {
  if (bytes.size() < 5 || bytes[0] != 'R' || bytes[1] != 'G' || bytes[2] != 'm' || bytes[3] != 'e')
    return 0;
  // v7's version is a uint32 (7 0 0 0), v18's a uint8 followed by the packet number.
  if (bytes.size() >= 8 && bytes[4] == 7 && bytes[5] == 0 && bytes[6] == 0 && bytes[7] == 0) return 7;
  if (bytes[4] == v18::kVersion) return v18::kVersion;
  return 0;
}

}  // namespace gc
