#include "GameModel.hpp"

#include <algorithm>
#include <cmath>

#include "GcJson.hpp"
#include "gamecontroller/GameControlV18.hpp"
#include "gamecontroller/GameControlV7.hpp"

namespace gcsim {

GameModel::GameModel() {
  teams[0].number = 19;
  teams[0].colour = gc::TeamColour::Blue;
  teams[1].number = 1;
  teams[1].colour = gc::TeamColour::Red;
  kickingTeam = teams[0].number;
}

TeamModel* GameModel::team(int number) {
  for (TeamModel& t : teams)
    if (t.number == number) return &t;
  return nullptr;
}
const TeamModel* GameModel::team(int number) const {
  return const_cast<GameModel*>(this)->team(number);
}

void GameModel::advance(double seconds) {
  if (seconds <= 0) return;
  elapsedS += seconds;
  if (state == gc::GameState::Playing) secsRemaining = std::max(0.0, secsRemaining - seconds);
  secondaryTime = std::max(0.0, secondaryTime - seconds);
  for (TeamModel& t : teams)
    for (PlayerModel& p : t.players)
      if (p.penalty != 0 && p.timed) {
        p.secsTillUnpenalised -= seconds;
        if (p.secsTillUnpenalised <= 0) p = PlayerModel{};
      }
}

namespace {
std::uint16_t wholeSeconds(double s) {
  return static_cast<std::uint16_t>(std::clamp(std::ceil(s), 0.0, 65535.0));
}
}  // namespace

std::vector<std::uint8_t> GameModel::encode(int version) {
  if (version == 7) {
    gc::v7::ControlData d;
    d.playersPerTeam = static_cast<std::uint8_t>(std::min<std::size_t>(playersPerTeam, gc::v7::kMaxPlayers));
    d.state = static_cast<std::uint8_t>(std::min(state, gc::GameState::Finished));
    d.firstHalf = firstHalf ? 1 : 0;
    const TeamModel* kicking = team(kickingTeam);
    d.kickOffTeam = !kicking ? gc::v7::kDropBall
                    : kicking->colour == gc::TeamColour::Blue ? gc::v7::kTeamBlue
                                                              : gc::v7::kTeamRed;
    d.secondaryState = static_cast<std::uint8_t>(std::min(phase, gc::GamePhase::Overtime));
    const TeamModel* dropper = team(dropInTeam);
    d.dropInTeam = !dropper || dropper->colour == gc::TeamColour::Blue ? gc::v7::kTeamBlue : gc::v7::kTeamRed;
    d.dropInTime = lastDropInS < 0 ? 0xFFFF : wholeSeconds(elapsedS - lastDropInS);
    d.secsRemaining = static_cast<std::uint32_t>(std::ceil(secsRemaining));
    for (std::size_t i = 0; i < 2; ++i) {
      const TeamModel& t = teams[i];
      gc::v7::TeamInfo& o = d.teams[i];
      o.teamNumber = t.number;
      // v7 knows blue and red only (the sender refuses scripts that use others with v7).
      o.teamColour = t.colour == gc::TeamColour::Blue ? gc::v7::kTeamBlue : gc::v7::kTeamRed;
      // Assumed 2010 pairing: the blue team's goal is the blue one in the first half; the
      // teams change ends at half time, so in the second it is the yellow one (as the
      // simulator's referee and runswift's gamecontroller.ourgoal default have it). A fixed
      // colour left one team of every half localised at the mirrored spot.
      const bool blueGoal = (t.colour == gc::TeamColour::Blue) == firstHalf;
      o.goalColour = bothGoalsYellow ? gc::v7::kGoalYellow : blueGoal ? gc::v7::kGoalBlue : gc::v7::kGoalYellow;
      o.score = t.score;
      for (std::size_t p = 0; p < gc::v7::kMaxPlayers; ++p) {
        o.players[p].penalty = t.players[p].penalty;
        o.players[p].secsTillUnpenalised = wholeSeconds(t.players[p].secsTillUnpenalised);
      }
    }
    return gc::v7::encode(d);
  }
  gc::v18::ControlData d;
  d.packetNumber = packetNumber++;
  d.playersPerTeam = playersPerTeam;
  d.gamePhase = static_cast<std::uint8_t>(phase);
  d.state = static_cast<std::uint8_t>(state);
  d.setPlay = static_cast<std::uint8_t>(setPlay);
  d.firstHalf = firstHalf ? 1 : 0;
  d.kickingTeam = kickingTeam >= 0 ? static_cast<std::uint8_t>(kickingTeam) : 255;
  d.secsRemaining = static_cast<std::int16_t>(std::clamp(std::ceil(secsRemaining), -32768.0, 32767.0));
  d.secondaryTime = static_cast<std::int16_t>(std::clamp(std::ceil(secondaryTime), 0.0, 32767.0));
  for (std::size_t i = 0; i < 2; ++i) {
    const TeamModel& t = teams[i];
    gc::v18::TeamInfo& o = d.teams[i];
    o.teamNumber = t.number;
    o.fieldPlayerColour = static_cast<std::uint8_t>(t.colour);
    o.goalkeeperColour = static_cast<std::uint8_t>(t.colour);
    o.goalkeeper = t.goalkeeper;
    o.score = t.score;
    o.penaltyShot = t.penaltyShot;
    o.singleShots = t.singleShots;
    o.messageBudget = t.messageBudget;
    for (std::size_t p = 0; p < gc::v18::kMaxPlayers; ++p) {
      o.players[p].penalty = static_cast<std::uint8_t>(std::min<std::uint16_t>(t.players[p].penalty, 255));
      o.players[p].secsTillUnpenalised =
          static_cast<std::uint8_t>(std::min<std::uint16_t>(wholeSeconds(t.players[p].secsTillUnpenalised), 255));
    }
  }
  return gc::v18::encode(d);
}

std::optional<std::string> GameModel::applyReturn(std::span<const std::uint8_t> bytes, int version) {
  if (version == 7) {
    auto r = gc::v7::decodeReturn(bytes);
    if (!r) return std::nullopt;
    TeamModel* t = team(r->team);
    if (t && r->player >= 1 && r->player <= gc::v7::kMaxPlayers) {
      const std::size_t slot = t == &teams[0] ? 0 : 1, i = r->player - 1u;
      returns.lastHeardS[slot][i] = elapsedS;
      if (r->message != returns.lastMessage[slot][i]) {
        PlayerModel& p = t->players[i];
        if (r->message == gc::v7::kManualPenalise) p = PlayerModel{gc::v7::kPenaltyManual, 0, false};
        if (r->message == gc::v7::kManualUnpenalise) p = PlayerModel{};
      }
      returns.lastMessage[slot][i] = r->message;
    }
    return gcjson::toJson(*r);
  }
  auto r = gc::v18::decodeReturn(bytes);
  if (!r) return std::nullopt;
  if (TeamModel* t = team(r->teamNum); t && r->playerNum >= 1 && r->playerNum <= kMaxPlayers)
    returns.lastHeardS[t == &teams[0] ? 0 : 1][r->playerNum - 1u] = elapsedS;
  return gcjson::toJson(*r);
}

bool GameModel::online(int teamNumber, int player) const {
  const TeamModel* t = team(teamNumber);
  if (!t || player < 1 || player > static_cast<int>(kMaxPlayers)) return false;
  const double heard = returns.lastHeardS[t == &teams[0] ? 0 : 1][static_cast<std::size_t>(player - 1)];
  return heard >= 0 && elapsedS - heard <= 2.0;
}

}  // namespace gcsim
