#include "GcJson.hpp"

#include <utility>

#include "gamecontroller/GameInterpreter.hpp"

namespace gcjson {

using gc::v18::ControlData;

namespace {
Json value(const gc::v7::ControlData& d);
Json value(const gc::v18::ControlData& d);
Json value(const gc::v7::ReturnData& r);
Json value(const gc::v18::ReturnData& r);
Json value(const gc::GameInfo& g);
}  // namespace

std::string dump(const Json& j) {
  // Strings from files and sockets need not be UTF-8: replace, never throw.
  return j.dump(-1, ' ', false, Json::error_handler_t::replace);
}

std::string toJson(const gc::v7::ControlData& d) { return dump(value(d)); }
std::string toJson(const gc::v18::ControlData& d) { return dump(value(d)); }
std::string toJson(const gc::v7::ReturnData& r) { return dump(value(r)); }
std::string toJson(const gc::v18::ReturnData& r) { return dump(value(r)); }
std::string toJson(const gc::GameInfo& g) { return dump(value(g)); }

namespace {

// A team's robots as both versions send them: the penalty, its name, the seconds left.
template <typename Team, typename PenaltyName>
Json playersOf(const Team& t, PenaltyName penaltyName) {
  Json players = Json::array();
  for (const auto& p : t.players)
    players.push_back({{"penalty", p.penalty},
                       {"penaltyName", penaltyName(p.penalty)},
                       {"secsTillUnpenalised", p.secsTillUnpenalised}});
  return players;
}

Json value(const gc::v7::ControlData& d) {
  Json teams = Json::array();
  for (const auto& t : d.teams) {
    teams.push_back({{"teamNumber", t.teamNumber},
                     {"teamColour", t.teamColour},
                     {"goalColour", t.goalColour},
                     {"score", t.score},
                     {"players", playersOf(t, gc::v7::penaltyName)}});
  }
  return {{"playersPerTeam", d.playersPerTeam},
          {"state", d.state},
          {"stateName", gc::name(static_cast<gc::GameState>(d.state))},
          {"firstHalf", d.firstHalf},
          {"kickOffTeam", d.kickOffTeam},
          {"secondaryState", d.secondaryState},
          {"dropInTeam", d.dropInTeam},
          {"dropInTime", d.dropInTime},
          {"secsRemaining", d.secsRemaining},
          {"teams", std::move(teams)}};
}

Json value(const gc::v18::ControlData& d) {
  Json teams = Json::array();
  for (const auto& t : d.teams) {
    teams.push_back({{"teamNumber", t.teamNumber},
                     {"fieldPlayerColour", t.fieldPlayerColour},
                     {"goalkeeperColour", t.goalkeeperColour},
                     {"goalkeeper", t.goalkeeper},
                     {"score", t.score},
                     {"penaltyShot", t.penaltyShot},
                     {"singleShots", t.singleShots},
                     {"messageBudget", t.messageBudget},
                     {"players", playersOf(t, gc::v18::penaltyName)}});
  }
  return {{"packetNumber", d.packetNumber},
          {"playersPerTeam", d.playersPerTeam},
          {"competitionPhase", d.competitionPhase},
          {"competitionType", d.competitionType},
          {"gamePhase", d.gamePhase},
          {"state", d.state},
          {"stateName", gc::name(static_cast<gc::GameState>(d.state))},
          {"setPlay", d.setPlay},
          {"firstHalf", d.firstHalf},
          {"kickingTeam", d.kickingTeam},
          {"secsRemaining", d.secsRemaining},
          {"secondaryTime", d.secondaryTime},
          {"teams", std::move(teams)}};
}

Json value(const gc::v7::ReturnData& r) {
  const char* msg = r.message == gc::v7::kManualPenalise     ? "MANUAL_PENALISE"
                    : r.message == gc::v7::kManualUnpenalise ? "MANUAL_UNPENALISE"
                                                             : "ALIVE";
  return {{"version", gc::v7::kReturnVersion},
          {"team", r.team},
          {"player", r.player},
          {"message", r.message},
          {"messageName", msg}};
}

Json value(const gc::v18::ReturnData& r) {
  Json pose = Json::array(), ball = Json::array();
  for (float f : r.pose) pose.push_back(f);
  for (float f : r.ball) ball.push_back(f);
  return {{"version", gc::v18::kReturnVersion},
          {"playerNum", r.playerNum},
          {"teamNum", r.teamNum},
          {"fallen", r.fallen},
          {"pose", std::move(pose)},
          {"ballAge", r.ballAge},
          {"ball", std::move(ball)}};
}

Json value(const gc::GameInfo& g) {
  return {{"source", gc::name(g.source)},
          {"state", gc::name(g.state)},
          {"phase", gc::name(g.phase)},
          {"setPlay", gc::name(g.setPlay)},
          {"setPlayOurs", g.setPlayOurs},
          {"firstHalf", g.firstHalf},
          {"kickoff", gc::name(g.kickoff)},
          {"secsRemaining", g.secsRemaining},
          {"ourTeam", g.ourTeam},
          {"opponentTeam", g.opponentTeam},
          {"ourColour", gc::name(g.ourColour)},
          {"ourGoalColour", gc::name(g.ourGoalColour)},
          {"ourScore", g.ourScore},
          {"opponentScore", g.opponentScore},
          {"penalised", g.penalised},
          {"penalty", g.penalty},
          {"penaltyName", gc::penaltyName(g.protocolVersion, g.penalty)},
          {"secsTillUnpenalised", g.secsTillUnpenalised}};
}

Json rejected(gc::Rejection r) { return {{"rejected", gc::name(r)}}; }

}  // namespace

Json describeDatagram(std::span<const std::uint8_t> bytes, const DecodeOptions& o) {
  // Return packets ("RGrt") travel on the same ports in v7 and show up in captures.
  if (bytes.size() >= 4 && bytes[0] == 'R' && bytes[1] == 'G' && bytes[2] == 'r' && bytes[3] == 't') {
    const bool v7 = bytes.size() >= 8 && bytes[4] == gc::v7::kReturnVersion && bytes[5] == 0;
    if (v7) {
      auto r = gc::v7::decodeReturn(bytes);
      return r ? Json{{"return", value(*r)}} : rejected(r.rejection());
    }
    auto r = gc::v18::decodeReturn(bytes);
    return r ? Json{{"return", value(*r)}} : rejected(r.rejection());
  }
  int version = o.version;
  if (version == 0) version = gc::sniffVersion(bytes);
  if (version == 0) {
    // Neither version: say whether it is the header or the version that is wrong.
    auto r = gc::v7::decode(bytes);
    return rejected(r.rejection());
  }
  Json body = Json::object();
  auto describe = [&](const auto& d) {
    body["version"] = version;
    body["packet"] = value(*d);
    if (o.team) {
      auto g = gc::interpret(*d, *o.team, o.player);
      if (g) body["ours"] = value(*g);
      else body["rejected"] = gc::name(g.rejection());
    }
  };
  if (version == 7) {
    auto d = gc::v7::decode(bytes);
    if (!d) return rejected(d.rejection());
    describe(d);
  } else {
    auto d = gc::v18::decode(bytes);
    if (!d) return rejected(d.rejection());
    describe(d);
  }
  return body;
}

}  // namespace gcjson
