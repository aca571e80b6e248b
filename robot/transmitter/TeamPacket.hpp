// The team packet (§3.4.2): what each robot broadcasts to its team-mates at 5 Hz. The 2010
// code broadcast a raw C++ struct (BroadcastData, digest §1.3.8); this is a versioned,
// portable layout with a magic number instead, so robots built from different sources (or by
// different compilers) refuse each other's packets rather than misreading them.
//
// "RSTM" version 1, 100 bytes, little-endian, floats IEEE 754 binary32:
//   off size field
//     0    4 magic "RSTM"
//     4    1 version = 1
//     5    1 team number
//     6    1 player number (1..kMaxPlayer)
//     7    1 flags: bit 0 fallen, bit 1 penalised; other bits must be 0
//     8    4 sequence (uint32, +1 per packet; a restarted transmitter starts again at 0)
//    12    4 uptime ms (uint32, since the sender's process started; orders its packets)
//    16   12 pose x mm, y mm, theta rad
//    28   24 pose covariance xx, xy, xt, yy, yt, tt (mm^2, mm^2, mm rad, mm^2, mm rad, rad^2)
//    52    8 ball field x mm, y mm
//    60   12 ball field covariance xx, xy, yy (mm^2)
//    72    8 ball robot-relative distance mm, heading rad
//    80   12 its covariance dd, dh, hh (mm^2, mm rad, rad^2)
//    92    4 ball age ms at sending (uint32; 0xFFFFFFFF never seen)
//    96    1 action: ActionCommand::Body::ActionType (a change of that enum needs a new version)
//    97    3 reserved, 0
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string_view>
#include <vector>

#include "gamecontroller/Parsed.hpp"

namespace teamcomm {

inline constexpr std::uint8_t kVersion = 1;
inline constexpr std::size_t kPacketSize = 100;
inline constexpr std::uint8_t kMaxPlayer = 20;  // the largest team any GameController knows
inline constexpr std::uint32_t kBallNeverSeen = 0xFFFFFFFFu;
inline constexpr std::uint8_t kFlagFallen = 1u << 0;
inline constexpr std::uint8_t kFlagPenalised = 1u << 1;

struct TeamPacket {
  std::uint8_t team = 0;
  std::uint8_t player = 0;
  std::uint8_t flags = 0;
  std::uint32_t sequence = 0;
  std::uint32_t uptimeMs = 0;
  std::array<float, 3> pose{};     // x mm, y mm, theta rad
  std::array<float, 6> poseVar{};  // xx, xy, xt, yy, yt, tt
  std::array<float, 2> ball{};     // field x, y mm
  std::array<float, 3> ballVar{};  // xx, xy, yy
  std::array<float, 2> ballRr{};   // distance mm, heading rad
  std::array<float, 3> ballRrVar{};  // dd, dh, hh
  std::uint32_t ballAgeMs = kBallNeverSeen;
  std::uint8_t action = 0;
  friend bool operator==(const TeamPacket&, const TeamPacket&) = default;
};

enum class Rejection : std::uint8_t {
  TooShort,
  TooLong,
  WrongMagic,
  WrongVersion,
  BadValue,      // NaN/inf, negative variance, player 0 or > kMaxPlayer, unknown action/flags
  OwnPacket,     // our own broadcast coming back
  OtherTeam,
  NoSuchPlayer,  // a player number our team does not have (receiver.players)
  Duplicate,     // the same packet again
  Old,           // older than what we have from that player (reordered)
  Late,          // so delayed that its data is older than receiver.timeout
  kCount
};
inline constexpr std::size_t kRejectionCount = static_cast<std::size_t>(Rejection::kCount);
std::string_view name(Rejection r);

std::vector<std::uint8_t> encode(const TeamPacket& p);
// Checks, in order: enough bytes for magic and version, magic, version, exact length, values.
Parsed<TeamPacket, Rejection> decode(std::span<const std::uint8_t> bytes);

}  // namespace teamcomm
