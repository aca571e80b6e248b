#include "transmitter/TeamPacket.hpp"

#include <cmath>

#include "gamecontroller/ByteIo.hpp"
#include "types/ActionCommand.hpp"

namespace teamcomm {
namespace {

constexpr auto kMagic = bytes::tag("RSTM");
constexpr std::uint8_t kKnownFlags = kFlagFallen | kFlagPenalised;

template <std::size_t N>
void put(bytes::Writer& w, const std::array<float, N>& a) {
  for (float f : a) w.f32(f);
}
template <std::size_t N>
void get(bytes::Reader& r, std::array<float, N>& a) {
  for (float& f : a) f = r.f32();
}
template <std::size_t N>
bool finite(const std::array<float, N>& a) {
  for (float f : a)
    if (!std::isfinite(f)) return false;
  return true;
}

}  // namespace

std::string_view name(Rejection r) {
  switch (r) {
    case Rejection::TooShort: return "too_short";
    case Rejection::TooLong: return "too_long";
    case Rejection::WrongMagic: return "wrong_magic";
    case Rejection::WrongVersion: return "wrong_version";
    case Rejection::BadValue: return "bad_value";
    case Rejection::OwnPacket: return "own_packet";
    case Rejection::OtherTeam: return "other_team";
    case Rejection::NoSuchPlayer: return "no_such_player";
    case Rejection::Duplicate: return "duplicate";
    case Rejection::Old: return "old";
    case Rejection::Late: return "late";
    case Rejection::kCount: break;
  }
  return "unknown";
}

std::vector<std::uint8_t> encode(const TeamPacket& p) {
  bytes::Writer w(kPacketSize);
  w.raw(kMagic);
  w.u8(kVersion);
  w.u8(p.team);
  w.u8(p.player);
  w.u8(p.flags);
  w.u32(p.sequence);
  w.u32(p.uptimeMs);
  put(w, p.pose);
  put(w, p.poseVar);
  put(w, p.ball);
  put(w, p.ballVar);
  put(w, p.ballRr);
  put(w, p.ballRrVar);
  w.u32(p.ballAgeMs);
  w.u8(p.action);
  w.zeros(3);
  return w.take();
}

Parsed<TeamPacket, Rejection> decode(std::span<const std::uint8_t> bytes) {
  if (bytes.size() < 5) return Rejection::TooShort;
  bytes::Reader r(bytes);
  if (r.raw<4>() != kMagic) return Rejection::WrongMagic;
  if (r.u8() != kVersion) return Rejection::WrongVersion;
  if (bytes.size() < kPacketSize) return Rejection::TooShort;
  if (bytes.size() > kPacketSize) return Rejection::TooLong;
  TeamPacket p;
  p.team = r.u8();
  p.player = r.u8();
  p.flags = r.u8();
  p.sequence = r.u32();
  p.uptimeMs = r.u32();
  get(r, p.pose);
  get(r, p.poseVar);
  get(r, p.ball);
  get(r, p.ballVar);
  get(r, p.ballRr);
  get(r, p.ballRrVar);
  p.ballAgeMs = r.u32();
  p.action = r.u8();
  const auto reserved = r.raw<3>();
  if (!r.ok()) return Rejection::TooShort;

  if (p.player == 0 || p.player > kMaxPlayer) return Rejection::BadValue;
  if ((p.flags & ~kKnownFlags) != 0) return Rejection::BadValue;
  if (reserved[0] != 0 || reserved[1] != 0 || reserved[2] != 0) return Rejection::BadValue;
  if (p.action >= ActionCommand::Body::NUMBER_OF_ACTION_TYPES) return Rejection::BadValue;
  if (!finite(p.pose) || !finite(p.poseVar) || !finite(p.ball) || !finite(p.ballVar) ||
      !finite(p.ballRr) || !finite(p.ballRrVar))
    return Rejection::BadValue;
  // Variances (the diagonal of each covariance) cannot be negative.
  if (p.poseVar[0] < 0 || p.poseVar[3] < 0 || p.poseVar[5] < 0 || p.ballVar[0] < 0 ||
      p.ballVar[2] < 0 || p.ballRrVar[0] < 0 || p.ballRrVar[2] < 0 || p.ballRr[0] < 0)
    return Rejection::BadValue;
  return p;
}

}  // namespace teamcomm
