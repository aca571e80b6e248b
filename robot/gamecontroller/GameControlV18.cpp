#include "gamecontroller/GameControlV18.hpp"

#include <cmath>

#include "gamecontroller/ByteIo.hpp"

namespace gc::v18 {
namespace {

constexpr auto kHeader = bytes::tag("RGme");
constexpr auto kReturnHeader = bytes::tag("RGrt");

// Each packet's fields in wire order, once: IO is bytes::Writer (encoding, T const) or
// bytes::Reader (decoding), whose u8(v) ... f32(v) write or read the field.
template <typename IO, typename T>
void teamFields(IO& io, T& t) {
  io.u8(t.teamNumber);
  io.u8(t.fieldPlayerColour);
  io.u8(t.goalkeeperColour);
  io.u8(t.goalkeeper);
  io.u8(t.score);
  io.u8(t.penaltyShot);
  io.u16(t.singleShots);
  io.u16(t.messageBudget);
  for (auto& p : t.players) {
    io.u8(p.penalty);
    io.u8(p.secsTillUnpenalised);
  }
}

// After the header and version.
template <typename IO, typename D>
void controlFields(IO& io, D& d) {
  io.u8(d.packetNumber);
  io.u8(d.playersPerTeam);
  io.u8(d.competitionPhase);
  io.u8(d.competitionType);
  io.u8(d.gamePhase);
  io.u8(d.state);
  io.u8(d.setPlay);
  io.u8(d.firstHalf);
  io.u8(d.kickingTeam);
  io.i16(d.secsRemaining);
  io.i16(d.secondaryTime);
  for (auto& t : d.teams) teamFields(io, t);
}

template <typename IO, typename R>
void returnFields(IO& io, R& rd) {
  io.u8(rd.playerNum);
  io.u8(rd.teamNum);
  io.u8(rd.fallen);
  for (auto& f : rd.pose) io.f32(f);
  io.f32(rd.ballAge);
  for (auto& f : rd.ball) io.f32(f);
}

}  // namespace

std::vector<std::uint8_t> encode(const ControlData& d) {
  return bytes::writePacket(kHeader, kVersion, kPacketSize, [&](bytes::Writer& w) { controlFields(w, d); });
}

Parsed<ControlData, Rejection> decode(std::span<const std::uint8_t> bytes) {
  bytes::Reader r(bytes);
  if (const auto no = bytes::checkStart(r, kHeader, Rejection::WrongHeader, kVersion, kPacketSize)) return *no;

  ControlData d;
  controlFields(r, d);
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
  return bytes::writePacket(kReturnHeader, kReturnVersion, kReturnSize,
                            [&](bytes::Writer& w) { returnFields(w, rd); });
}

Parsed<ReturnData, Rejection> decodeReturn(std::span<const std::uint8_t> bytes) {
  bytes::Reader r(bytes);
  if (const auto no = bytes::checkStart(r, kReturnHeader, Rejection::WrongHeader, kReturnVersion, kReturnSize))
    return *no;
  ReturnData rd;
  returnFields(r, rd);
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
