// RoboCupGameControlData protocol version 18: today's SPL GameController (2025 era). Broadcast
// at 2 Hz on UDP 3838; robots send status ("return") packets to the GameController on UDP 3939.
// Written from our knowledge of the official RoboCupGameControlData.h (the field order was
// checked against a public copy of the header); every multi-byte field is little-endian.
//
//   off size field
//     0    4 header "RGme"
//     4    1 version (uint8) = 18
//     5    1 packetNumber      incremented per packet, wrapping
//     6    1 playersPerTeam
//     7    1 competitionPhase  ROUNDROBIN 0, PLAYOFF 1
//     8    1 competitionType   NORMAL 0, ... (carried through unchecked: unsure of the 2025 list)
//     9    1 gamePhase         NORMAL 0, PENALTYSHOOT 1, OVERTIME 2, TIMEOUT 3
//    10    1 state             INITIAL 0, READY 1, SET 2, PLAYING 3, FINISHED 4, STANDBY 5
//    11    1 setPlay           NONE 0, GOAL_KICK 1, PUSHING_FREE_KICK 2, CORNER_KICK 3,
//                              KICK_IN 4, PENALTY_KICK 5
//    12    1 firstHalf
//    13    1 kickingTeam       a team *number* (kick-off or set play)
//    14    2 secsRemaining     (int16) in the half
//    16    2 secondaryTime     (int16) e.g. remaining READY time, until the set play ends
//    18   50 teams[0]          TeamInfo
//    68   50 teams[1]
//   TeamInfo (50 bytes): teamNumber u8, fieldPlayerColour u8, goalkeeperColour u8,
//   goalkeeper u8 (player number), score u8, penaltyShot u8, singleShots u16 (bit i = shot i
//   scored), messageBudget u16 (team messages left), players[20] of RobotInfo
//   {penalty u8, secsTillUnpenalised u8}.
//   Colours: BLUE 0, RED 1, YELLOW 2, BLACK 3, WHITE 4, GREEN 5, ORANGE 6, PURPLE 7, BROWN 8,
//   GRAY 9.
// Total 118 bytes. The teams are ordered by the GameController (not by colour); we find ours
// by number.
//
// RoboCupGameControlReturnData "RGrt" version 4, 32 bytes, robot -> GameController:
//     0    4 header "RGrt"
//     4    1 version = 4
//     5    1 playerNum (1-based)
//     6    1 teamNum
//     7    1 fallen   1 = fallen, 0 = can play
//     8   12 pose[3]  float32: x mm, y mm, theta rad (field frame, x towards the goal we attack)
//    20    4 ballAge  float32 seconds since the ball was last seen, -1 if never
//    24    8 ball[2]  float32 robot-relative x, y mm
// Version 4 has no manual penalise message: with this version the GameController alone
// penalises, and the chest button acts only when no GameController is heard.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string_view>
#include <vector>

#include "gamecontroller/Parsed.hpp"
#include "gamecontroller/Rejection.hpp"

namespace gc::v18 {

inline constexpr std::uint8_t kVersion = 18;
inline constexpr std::size_t kMaxPlayers = 20;
inline constexpr std::size_t kTeamInfoSize = 10 + kMaxPlayers * 2;  // 50
inline constexpr std::size_t kPacketSize = 18 + 2 * kTeamInfoSize;  // 118
inline constexpr std::uint8_t kMaxState = 5;        // STANDBY
inline constexpr std::uint8_t kMaxGamePhase = 3;    // TIMEOUT
inline constexpr std::uint8_t kMaxSetPlay = 5;      // PENALTY_KICK
inline constexpr std::uint8_t kMaxCompetitionPhase = 1;
inline constexpr std::uint8_t kMaxColour = 9;       // GRAY
inline constexpr std::uint8_t kPenaltyNone = 0;
inline constexpr std::uint8_t kPenaltySubstitute = 14;
inline constexpr std::uint8_t kPenaltyManual = 15;

struct RobotInfo {
  std::uint8_t penalty = kPenaltyNone;
  std::uint8_t secsTillUnpenalised = 0;
  friend bool operator==(const RobotInfo&, const RobotInfo&) = default;
};

struct TeamInfo {
  std::uint8_t teamNumber = 0;
  std::uint8_t fieldPlayerColour = 0;
  std::uint8_t goalkeeperColour = 0;
  std::uint8_t goalkeeper = 1;
  std::uint8_t score = 0;
  std::uint8_t penaltyShot = 0;
  std::uint16_t singleShots = 0;
  std::uint16_t messageBudget = 0;
  std::array<RobotInfo, kMaxPlayers> players{};
  friend bool operator==(const TeamInfo&, const TeamInfo&) = default;
};

struct ControlData {
  std::uint8_t packetNumber = 0;
  std::uint8_t playersPerTeam = 0;
  std::uint8_t competitionPhase = 0;
  std::uint8_t competitionType = 0;
  std::uint8_t gamePhase = 0;
  std::uint8_t state = 0;
  std::uint8_t setPlay = 0;
  std::uint8_t firstHalf = 1;
  std::uint8_t kickingTeam = 0;
  std::int16_t secsRemaining = 0;
  std::int16_t secondaryTime = 0;
  std::array<TeamInfo, 2> teams{};
  friend bool operator==(const ControlData&, const ControlData&) = default;
};

inline constexpr std::uint8_t kReturnVersion = 4;
inline constexpr std::size_t kReturnSize = 32;

struct ReturnData {
  std::uint8_t playerNum = 0;
  std::uint8_t teamNum = 0;
  std::uint8_t fallen = 0;
  std::array<float, 3> pose{};  // mm, mm, rad
  float ballAge = -1.0f;        // s, -1 never seen
  std::array<float, 2> ball{};  // mm robot-relative
  friend bool operator==(const ReturnData&, const ReturnData&) = default;
};

std::vector<std::uint8_t> encode(const ControlData& d);
// Checks, in this order: enough bytes for header and version, header, version, exact length,
// then the value range of the enumerated fields we act on.
Parsed<ControlData, Rejection> decode(std::span<const std::uint8_t> bytes);

std::vector<std::uint8_t> encodeReturn(const ReturnData& r);
// Also rejects non-finite floats: a status packet with a NaN pose is malformed.
Parsed<ReturnData, Rejection> decodeReturn(std::span<const std::uint8_t> bytes);

// PENALTY_* names of this version ("NONE", "PLAYER_PUSHING", ...); "UNKNOWN" otherwise.
std::string_view penaltyName(std::uint8_t penalty);

}  // namespace gc::v18
