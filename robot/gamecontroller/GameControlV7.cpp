#include "gamecontroller/GameControlV7.hpp"

#include "gamecontroller/ByteIo.hpp"

namespace gc::v7 {
namespace {

constexpr auto kHeader = bytes::tag("RGme");
constexpr auto kReturnHeader = bytes::tag("RGrt");

void writeTeam(bytes::Writer& w, const TeamInfo& t) {
  w.u8(t.teamNumber);
  w.u8(t.teamColour);
  w.u8(t.goalColour);
  w.u8(t.score);
  for (const RobotInfo& p : t.players) {
    w.u16(p.penalty);
    w.u16(p.secsTillUnpenalised);
  }
}

TeamInfo readTeam(bytes::Reader& r) {
  TeamInfo t;
  t.teamNumber = r.u8();
  t.teamColour = r.u8();
  t.goalColour = r.u8();
  t.score = r.u8();
  for (RobotInfo& p : t.players) {
    p.penalty = r.u16();
    p.secsTillUnpenalised = r.u16();
  }
  return t;
}

}  // namespace

std::vector<std::uint8_t> encode(const ControlData& d) {
  bytes::Writer w(kPacketSize);
  w.raw(kHeader);
  w.u32(kVersion);
  w.u8(d.playersPerTeam);
  w.u8(d.state);
  w.u8(d.firstHalf);
  w.u8(d.kickOffTeam);
  w.u8(d.secondaryState);
  w.u8(d.dropInTeam);
  w.u16(d.dropInTime);
  w.u32(d.secsRemaining);
  for (const TeamInfo& t : d.teams) writeTeam(w, t);
  return w.take();
}

Parsed<ControlData, Rejection> decode(std::span<const std::uint8_t> bytes) {
  // Header and version first, so a packet of another version is named as such rather than
  // as "too long" (a version-18 GameController on the field is the likely cause).
  if (bytes.size() < 8) return Rejection::TooShort;
  bytes::Reader r(bytes);
  if (r.raw<4>() != kHeader) return Rejection::WrongHeader;
  if (r.u32() != kVersion) return Rejection::WrongVersion;
  if (bytes.size() < kPacketSize) return Rejection::TooShort;
  if (bytes.size() > kPacketSize) return Rejection::TooLong;

  ControlData d;
  d.playersPerTeam = r.u8();
  d.state = r.u8();
  d.firstHalf = r.u8();
  d.kickOffTeam = r.u8();
  d.secondaryState = r.u8();
  d.dropInTeam = r.u8();
  d.dropInTime = r.u16();
  d.secsRemaining = r.u32();
  for (TeamInfo& t : d.teams) t = readTeam(r);
  if (!r.ok()) return Rejection::TooShort;  // unreachable after the length check

  if (d.playersPerTeam > kMaxPlayers || d.state > kMaxState || d.firstHalf > 1 ||
      d.kickOffTeam > kDropBall || d.secondaryState > kMaxSecondaryState ||
      d.dropInTeam > kDropBall)
    return Rejection::BadValue;
  for (const TeamInfo& t : d.teams)
    if (t.teamColour > kTeamRed || t.goalColour > kGoalYellow) return Rejection::BadValue;
  return d;
}

std::vector<std::uint8_t> encodeReturn(const ReturnData& rd) {
  bytes::Writer w(kReturnSize);
  w.raw(kReturnHeader);
  w.u32(kReturnVersion);
  w.u16(rd.team);
  w.u16(rd.player);
  w.u32(rd.message);
  return w.take();
}

Parsed<ReturnData, Rejection> decodeReturn(std::span<const std::uint8_t> bytes) {
  if (bytes.size() < 8) return Rejection::TooShort;
  bytes::Reader r(bytes);
  if (r.raw<4>() != kReturnHeader) return Rejection::WrongHeader;
  if (r.u32() != kReturnVersion) return Rejection::WrongVersion;
  if (bytes.size() < kReturnSize) return Rejection::TooShort;
  if (bytes.size() > kReturnSize) return Rejection::TooLong;
  ReturnData rd;
  rd.team = r.u16();
  rd.player = r.u16();
  rd.message = r.u32();
  if (rd.message > kAlive || rd.player == 0 || rd.player > kMaxPlayers) return Rejection::BadValue;
  return rd;
}

std::string_view penaltyName(std::uint16_t p) {
  switch (p) {
    case 0: return "NONE";
    case 1: return "BALL_HOLDING";
    case 2: return "PLAYER_PUSHING";
    case 3: return "OBSTRUCTION";
    case 4: return "INACTIVE_PLAYER";
    case 5: return "ILLEGAL_DEFENDER";
    case 6: return "LEAVING_THE_FIELD";
    case 7: return "PLAYING_WITH_HANDS";
    case 8: return "REQUEST_FOR_PICKUP";
    case 14: return "SUBSTITUTE";
    case kPenaltyManual: return "MANUAL";
    default: return "UNKNOWN";
  }
}

}  // namespace gc::v7
