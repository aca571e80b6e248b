#include "gamecontroller/GameControlV7.hpp"

#include "gamecontroller/ByteIo.hpp"

namespace gc::v7 {
namespace {

constexpr auto kHeader = bytes::tag("RGme");
constexpr auto kReturnHeader = bytes::tag("RGrt");

// Each packet's fields in wire order, once: IO is bytes::Writer (encoding, T const) or
// bytes::Reader (decoding), whose u8(v) ... u32(v) write or read the field.
template <typename IO, typename T>
void teamFields(IO& io, T& t) {
  io.u8(t.teamNumber);
  io.u8(t.teamColour);
  io.u8(t.goalColour);
  io.u8(t.score);
  for (auto& p : t.players) {
    io.u16(p.penalty);
    io.u16(p.secsTillUnpenalised);
  }
}

// After the header and version.
template <typename IO, typename D>
void controlFields(IO& io, D& d) {
  io.u8(d.playersPerTeam);
  io.u8(d.state);
  io.u8(d.firstHalf);
  io.u8(d.kickOffTeam);
  io.u8(d.secondaryState);
  io.u8(d.dropInTeam);
  io.u16(d.dropInTime);
  io.u32(d.secsRemaining);
  for (auto& t : d.teams) teamFields(io, t);
}

template <typename IO, typename R>
void returnFields(IO& io, R& rd) {
  io.u16(rd.team);
  io.u16(rd.player);
  io.u32(rd.message);
}

}  // namespace

std::vector<std::uint8_t> encode(const ControlData& d) {
  return bytes::writePacket(kHeader, kVersion, kPacketSize, [&](bytes::Writer& w) { controlFields(w, d); });
}

Parsed<ControlData, Rejection> decode(std::span<const std::uint8_t> bytes) {
  // Header and version first (checkStart): a version-18 GameController on the field is named
  // as such rather than as "too long".
  bytes::Reader r(bytes);
  if (const auto no = bytes::checkStart(r, kHeader, Rejection::WrongHeader, kVersion, kPacketSize)) return *no;

  ControlData d;
  controlFields(r, d);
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
  return bytes::writePacket(kReturnHeader, kReturnVersion, kReturnSize,
                            [&](bytes::Writer& w) { returnFields(w, rd); });
}

Parsed<ReturnData, Rejection> decodeReturn(std::span<const std::uint8_t> bytes) {
  bytes::Reader r(bytes);
  if (const auto no = bytes::checkStart(r, kReturnHeader, Rejection::WrongHeader, kReturnVersion, kReturnSize))
    return *no;
  ReturnData rd;
  returnFields(r, rd);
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
