#include "gamecontroller/GameControlV18.hpp"

#include <cmath>

#include "gamecontroller/ByteIo.hpp"

namespace gc::v18 {
namespace {

constexpr auto kHeader = bytes::tag("RGme");
constexpr auto kReturnHeader = bytes::tag("RGrt");

void writeTeam(bytes::Writer& w, const TeamInfo& t) {
  w.u8(t.teamNumber);
  w.u8(t.fieldPlayerColour);
  w.u8(t.goalkeeperColour);
  w.u8(t.goalkeeper);
  w.u8(t.score);
  w.u8(t.penaltyShot);
  w.u16(t.singleShots);
  w.u16(t.messageBudget);
  for (const RobotInfo& p : t.players) {
    w.u8(p.penalty);
    w.u8(p.secsTillUnpenalised);
  }
}

TeamInfo readTeam(bytes::Reader& r) {
  TeamInfo t;
  t.teamNumber = r.u8();
  t.fieldPlayerColour = r.u8();
  t.goalkeeperColour = r.u8();
  t.goalkeeper = r.u8();
  t.score = r.u8();
  t.penaltyShot = r.u8();
  t.singleShots = r.u16();
  t.messageBudget = r.u16();
  for (RobotInfo& p : t.players) {
    p.penalty = r.u8();
    p.secsTillUnpenalised = r.u8();
  }
  return t;
}

}  // namespace

std::vector<std::uint8_t> encode(const ControlData& d) {
  bytes::Writer w(kPacketSize);
  w.raw(kHeader);
  w.u8(kVersion);
  w.u8(d.packetNumber);
  w.u8(d.playersPerTeam);
  w.u8(d.competitionPhase);
  w.u8(d.competitionType);
  w.u8(d.gamePhase);
  w.u8(d.state);
  w.u8(d.setPlay);
  w.u8(d.firstHalf);
  w.u8(d.kickingTeam);
  w.i16(d.secsRemaining);
  w.i16(d.secondaryTime);
  for (const TeamInfo& t : d.teams) writeTeam(w, t);
  return w.take();
}

Parsed<ControlData, Rejection> decode(std::span<const std::uint8_t> bytes) {
  if (bytes.size() < 5) return Rejection::TooShort;
  bytes::Reader r(bytes);
  if (r.raw<4>() != kHeader) return Rejection::WrongHeader;
  if (r.u8() != kVersion) return Rejection::WrongVersion;
  if (bytes.size() < kPacketSize) return Rejection::TooShort;
  if (bytes.size() > kPacketSize) return Rejection::TooLong;

  ControlData d;
  d.packetNumber = r.u8();
  d.playersPerTeam = r.u8();
  d.competitionPhase = r.u8();
  d.competitionType = r.u8();
  d.gamePhase = r.u8();
  d.state = r.u8();
  d.setPlay = r.u8();
  d.firstHalf = r.u8();
  d.kickingTeam = r.u8();
  d.secsRemaining = r.i16();
  d.secondaryTime = r.i16();
  for (TeamInfo& t : d.teams) t = readTeam(r);
  if (!r.ok()) return Rejection::TooShort;

  if (d.playersPerTeam > kMaxPlayers || d.competitionPhase > kMaxCompetitionPhase ||
      d.gamePhase > kMaxGamePhase || d.state > kMaxState || d.setPlay > kMaxSetPlay ||
      d.firstHalf > 1)
    return Rejection::BadValue;
  for (const TeamInfo& t : d.teams)
    if (t.fieldPlayerColour > kMaxColour || t.goalkeeperColour > kMaxColour ||
        t.goalkeeper > kMaxPlayers)
      return Rejection::BadValue;
  return d;
}

std::vector<std::uint8_t> encodeReturn(const ReturnData& rd) {
  bytes::Writer w(kReturnSize);
  w.raw(kReturnHeader);
  w.u8(kReturnVersion);
  w.u8(rd.playerNum);
  w.u8(rd.teamNum);
  w.u8(rd.fallen);
  for (float f : rd.pose) w.f32(f);
  w.f32(rd.ballAge);
  for (float f : rd.ball) w.f32(f);
  return w.take();
}

Parsed<ReturnData, Rejection> decodeReturn(std::span<const std::uint8_t> bytes) {
  if (bytes.size() < 5) return Rejection::TooShort;
  bytes::Reader r(bytes);
  if (r.raw<4>() != kReturnHeader) return Rejection::WrongHeader;
  if (r.u8() != kReturnVersion) return Rejection::WrongVersion;
  if (bytes.size() < kReturnSize) return Rejection::TooShort;
  if (bytes.size() > kReturnSize) return Rejection::TooLong;
  ReturnData rd;
  rd.playerNum = r.u8();
  rd.teamNum = r.u8();
  rd.fallen = r.u8();
  for (float& f : rd.pose) f = r.f32();
  rd.ballAge = r.f32();
  for (float& f : rd.ball) f = r.f32();
  if (rd.playerNum == 0 || rd.playerNum > kMaxPlayers || rd.fallen > 1) return Rejection::BadValue;
  for (float f : rd.pose)
    if (!std::isfinite(f)) return Rejection::BadValue;
  for (float f : rd.ball)
    if (!std::isfinite(f)) return Rejection::BadValue;
  if (!std::isfinite(rd.ballAge)) return Rejection::BadValue;
  return rd;
}

std::string_view penaltyName(std::uint8_t p) {
  // Unsure: codes 10 and 11 are our recollection of the 2024/2025 additions.
  switch (p) {
    case 0: return "NONE";
    case 1: return "ILLEGAL_BALL_CONTACT";
    case 2: return "PLAYER_PUSHING";
    case 3: return "ILLEGAL_MOTION_IN_SET";
    case 4: return "INACTIVE_PLAYER";
    case 5: return "ILLEGAL_POSITION";
    case 6: return "LEAVING_THE_FIELD";
    case 7: return "REQUEST_FOR_PICKUP";
    case 8: return "LOCAL_GAME_STUCK";
    case 9: return "ILLEGAL_POSITION_IN_SET";
    case 10: return "PLAYER_STANCE";
    case 11: return "ILLEGAL_MOTION_IN_STANDBY";
    case kPenaltySubstitute: return "SUBSTITUTE";
    case kPenaltyManual: return "MANUAL";
    default: return "UNKNOWN";
  }
}

}  // namespace gc::v18
