#include "receiver/TeammateTracker.hpp"

namespace teamcomm {
namespace {
// Crystal clocks drift apart by well under 100 ppm; let the fastest-path estimate relax by
// 200 ppm so a slowly drifting offset is followed rather than held at its old minimum.
constexpr double kDriftAllowance = 200e-6;
// Consecutive late packets (rising uptimes) from an absent team-mate that mean a restart.
constexpr int kRestartRun = 3;
}  // namespace

TeammateTracker::TeammateTracker(const TeamCommConfig& config) : config_(config) {}

std::optional<Rejection> TeammateTracker::onDatagram(std::span<const std::uint8_t> bytes,
                                                     rstime::Microseconds now) {
  auto parsed = decode(bytes);
  std::optional<Rejection> why = parsed ? judge(*parsed, now) : parsed.rejection();
  if (why) ++data_.dropped[static_cast<std::size_t>(*why)];
  return why;
}

std::optional<Rejection> TeammateTracker::judge(const TeamPacket& p, rstime::Microseconds now) {
  if (p.team != config_.teamNumber) return Rejection::OtherTeam;
  if (p.player == config_.playerNumber) return Rejection::OwnPacket;
  if (p.player > config_.players) return Rejection::NoSuchPlayer;

  age(now);
  Teammate& m = data_.mates[p.player];
  Clock& clock = clocks_[p.player];
  const rstime::Microseconds uptimeUs = static_cast<rstime::Microseconds>(p.uptimeMs) * 1000;
  if (m.present) {
    if (p.uptimeMs == m.packet.uptimeMs && p.sequence == m.packet.sequence) {
      ++m.duplicates;
      return Rejection::Duplicate;
    }
    if (p.uptimeMs <= m.packet.uptimeMs) {
      ++m.old;
      return Rejection::Old;
    }
  }

  const rstime::Microseconds offset = now - uptimeUs;
  if (clock.valid) {
    clock.minOffsetUs += static_cast<rstime::Microseconds>(
        kDriftAllowance * static_cast<double>(now - clock.updatedUs));
    const rstime::Microseconds sentUs = std::min(offset, clock.minOffsetUs) + uptimeUs;
    if (now - sentUs > config_.timeoutUs) {
      // A run of "late" packets with rising uptimes from a team-mate that has aged out is not
      // one stray delayed packet: the sender restarted (uptime back near 0) or the path got
      // permanently slower. Start its clock afresh rather than ignore it for ever.
      clock.lateRun = (clock.lateRun > 0 && p.uptimeMs > clock.lastLateUptimeMs) ? clock.lateRun + 1 : 1;
      clock.lastLateUptimeMs = p.uptimeMs;
      if (m.present || clock.lateRun < kRestartRun) {
        ++m.late;
        return Rejection::Late;
      }
      clock.valid = false;
    }
  }
  clock.lateRun = 0;
  if (!clock.valid || offset < clock.minOffsetUs) clock.minOffsetUs = offset;
  clock.valid = true;
  clock.updatedUs = now;

  // Sequence gaps count as losses; a sequence that went backwards with a newer uptime is a
  // restarted transmitter module, not a loss.
  if (m.present && p.sequence > m.packet.sequence + 1u) m.lost += p.sequence - m.packet.sequence - 1u;
  m.present = true;
  m.packet = p;
  m.receivedUs = now;
  m.sentUs = clock.minOffsetUs + uptimeUs;
  ++m.accepted;
  ++data_.accepted;
  return std::nullopt;
}

void TeammateTracker::age(rstime::Microseconds now) {
  for (Teammate& m : data_.mates)
    if (m.present && m.ageUs(now) > config_.timeoutUs) m.present = false;
}

}  // namespace teamcomm
