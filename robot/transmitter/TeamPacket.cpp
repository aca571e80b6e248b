#include "transmitter/TeamPacket.hpp"

#include <cmath>

#include "gamecontroller/ByteIo.hpp"
#include "types/ActionCommand.hpp"

namespace teamcomm {
namespace {

constexpr auto kMagic = bytes::tag("RSTM");
constexpr std::uint8_t kKnownFlags = kFlagFallen | kFlagPenalised;

// The packet's fields in wire order after the magic and version, once: IO is bytes::Writer
// (encoding, P const) or bytes::Reader (decoding), whose u8(v) ... f32(v) write or read the field.
template <typename IO, typename P>
void fields(IO& io, P& p) {
  io.u8(p.team);
  io.u8(p.player);
  io.u8(p.flags);
  io.u32(p.sequence);
  io.u32(p.uptimeMs);
  const auto floats = [&io](auto& a) {
    for (auto& f : a) io.f32(f);
  };
  floats(p.pose);
  floats(p.poseVar);
  floats(p.ball);
  floats(p.ballVar);
  floats(p.ballRr);
  floats(p.ballRrVar);
  io.u32(p.ballAgeMs);
  io.u8(p.action);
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
  return bytes::writePacket(kMagic, kVersion, kPacketSize, [&](bytes::Writer& w) {
    fields(w, p);
    w.zeros(3);  // reserved
  });
}

Parsed<TeamPacket, Rejection> decode(std::span<const std::uint8_t> bytes) {
  bytes::Reader r(bytes);
  if (const auto no = bytes::checkStart(r, kMagic, Rejection::WrongMagic, kVersion, kPacketSize)) return *no;
  TeamPacket p;
  fields(r, p);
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
