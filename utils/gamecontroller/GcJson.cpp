#include "GcJson.hpp"

#include "Json.hpp"
#include "gamecontroller/GameInterpreter.hpp"

namespace gcjson {

using gc::v18::ControlData;

std::string toJson(const gc::v7::ControlData& d) {
  json::Array teams;
  for (const auto& t : d.teams) {
    json::Array players;
    for (const auto& p : t.players)
      players.raw(json::Object()
                      .num("penalty", p.penalty)
                      .str("penaltyName", gc::v7::penaltyName(p.penalty))
                      .num("secsTillUnpenalised", p.secsTillUnpenalised)
                      .str());
    teams.raw(json::Object()
                  .num("teamNumber", t.teamNumber)
                  .num("teamColour", t.teamColour)
                  .num("goalColour", t.goalColour)
                  .num("score", t.score)
                  .raw("players", players.str())
                  .str());
  }
  return json::Object()
      .num("playersPerTeam", d.playersPerTeam)
      .num("state", d.state)
      .str("stateName", gc::name(static_cast<gc::GameState>(d.state)))
      .num("firstHalf", d.firstHalf)
      .num("kickOffTeam", d.kickOffTeam)
      .num("secondaryState", d.secondaryState)
      .num("dropInTeam", d.dropInTeam)
      .num("dropInTime", d.dropInTime)
      .num("secsRemaining", d.secsRemaining)
      .raw("teams", teams.str())
      .str();
}

std::string toJson(const gc::v18::ControlData& d) {
  json::Array teams;
  for (const auto& t : d.teams) {
    json::Array players;
    for (const auto& p : t.players)
      players.raw(json::Object()
                      .num("penalty", p.penalty)
                      .str("penaltyName", gc::v18::penaltyName(p.penalty))
                      .num("secsTillUnpenalised", p.secsTillUnpenalised)
                      .str());
    teams.raw(json::Object()
                  .num("teamNumber", t.teamNumber)
                  .num("fieldPlayerColour", t.fieldPlayerColour)
                  .num("goalkeeperColour", t.goalkeeperColour)
                  .num("goalkeeper", t.goalkeeper)
                  .num("score", t.score)
                  .num("penaltyShot", t.penaltyShot)
                  .num("singleShots", t.singleShots)
                  .num("messageBudget", t.messageBudget)
                  .raw("players", players.str())
                  .str());
  }
  return json::Object()
      .num("packetNumber", d.packetNumber)
      .num("playersPerTeam", d.playersPerTeam)
      .num("competitionPhase", d.competitionPhase)
      .num("competitionType", d.competitionType)
      .num("gamePhase", d.gamePhase)
      .num("state", d.state)
      .str("stateName", gc::name(static_cast<gc::GameState>(d.state)))
      .num("setPlay", d.setPlay)
      .num("firstHalf", d.firstHalf)
      .num("kickingTeam", d.kickingTeam)
      .num("secsRemaining", d.secsRemaining)
      .num("secondaryTime", d.secondaryTime)
      .raw("teams", teams.str())
      .str();
}

std::string toJson(const gc::v7::ReturnData& r) {
  const char* msg = r.message == gc::v7::kManualPenalise     ? "MANUAL_PENALISE"
                    : r.message == gc::v7::kManualUnpenalise ? "MANUAL_UNPENALISE"
                                                             : "ALIVE";
  return json::Object()
      .num("version", gc::v7::kReturnVersion)
      .num("team", r.team)
      .num("player", r.player)
      .num("message", r.message)
      .str("messageName", msg)
      .str();
}

std::string toJson(const gc::v18::ReturnData& r) {
  json::Array pose, ball;
  for (float f : r.pose) pose.num(f);
  for (float f : r.ball) ball.num(f);
  return json::Object()
      .num("version", gc::v18::kReturnVersion)
      .num("playerNum", r.playerNum)
      .num("teamNum", r.teamNum)
      .num("fallen", r.fallen)
      .raw("pose", pose.str())
      .num("ballAge", r.ballAge)
      .raw("ball", ball.str())
      .str();
}

std::string toJson(const gc::GameInfo& g) {
  return json::Object()
      .str("source", gc::name(g.source))
      .str("state", gc::name(g.state))
      .str("phase", gc::name(g.phase))
      .str("setPlay", gc::name(g.setPlay))
      .boolean("setPlayOurs", g.setPlayOurs)
      .boolean("firstHalf", g.firstHalf)
      .str("kickoff", gc::name(g.kickoff))
      .num("secsRemaining", g.secsRemaining)
      .num("ourTeam", g.ourTeam)
      .num("opponentTeam", g.opponentTeam)
      .str("ourColour", gc::name(g.ourColour))
      .str("ourGoalColour", gc::name(g.ourGoalColour))
      .num("ourScore", g.ourScore)
      .num("opponentScore", g.opponentScore)
      .boolean("penalised", g.penalised)
      .num("penalty", g.penalty)
      .str("penaltyName", gc::penaltyName(g.protocolVersion, g.penalty))
      .num("secsTillUnpenalised", g.secsTillUnpenalised)
      .str();
}

std::string describeDatagram(std::span<const std::uint8_t> bytes, const DecodeOptions& o) {
  auto rejected = [](gc::Rejection r) { return "\"rejected\":" + json::quote(gc::name(r)); };
  // Return packets ("RGrt") travel on the same ports in v7 and show up in captures.
  if (bytes.size() >= 4 && bytes[0] == 'R' && bytes[1] == 'G' && bytes[2] == 'r' && bytes[3] == 't') {
    const bool v7 = bytes.size() >= 8 && bytes[4] == gc::v7::kReturnVersion && bytes[5] == 0;
    if (v7) {
      auto r = gc::v7::decodeReturn(bytes);
      return r ? "\"return\":" + toJson(*r) : rejected(r.rejection());
    }
    auto r = gc::v18::decodeReturn(bytes);
    return r ? "\"return\":" + toJson(*r) : rejected(r.rejection());
  }
  int version = o.version;
  if (version == 0) version = gc::sniffVersion(bytes);
  if (version == 0) {
    // Neither version: say whether it is the header or the version that is wrong.
    auto r = gc::v7::decode(bytes);
    return rejected(r.rejection());
  }
  std::string body;
  if (version == 7) {
    auto d = gc::v7::decode(bytes);
    if (!d) return rejected(d.rejection());
    body = "\"version\":7,\"packet\":" + toJson(*d);
    if (o.team) {
      auto g = gc::interpret(*d, *o.team, o.player);
      body += g ? ",\"ours\":" + toJson(*g) : "," + rejected(g.rejection());
    }
  } else {
    auto d = gc::v18::decode(bytes);
    if (!d) return rejected(d.rejection());
    body = "\"version\":18,\"packet\":" + toJson(*d);
    if (o.team) {
      auto g = gc::interpret(*d, *o.team, o.player);
      body += g ? ",\"ours\":" + toJson(*g) : "," + rejected(g.rejection());
    }
  }
  return body;
}

}  // namespace gcjson
