// RoboCupGameControlData protocol version 7: the GameController of 2010 (§3.4.1; digest
// §1.3.8). Broadcast on UDP 3838, 116 bytes, little-endian (the x86 GameController and the
// Nao's Geode agree; we decode explicitly either way):
//
//   off size field
//     0    4 header "RGme"
//     4    4 version (uint32) = 7
//     8    1 playersPerTeam
//     9    1 state            INITIAL 0, READY 1, SET 2, PLAYING 3, FINISHED 4
//    10    1 firstHalf        1 = first half
//    11    1 kickOffTeam      a team *colour*: TEAM_BLUE 0, TEAM_RED 1, DROPBALL 2
//    12    1 secondaryState   NORMAL 0, PENALTYSHOOT 1, OVERTIME 2
//    13    1 dropInTeam       colour of the team that caused the last drop-in
//    14    2 dropInTime       seconds since the last drop-in, 0xFFFF before the first
//    16    4 secsRemaining    (uint32) in the half
//    20   48 teams[0]         TeamInfo
//    68   48 teams[1]
//   TeamInfo: teamNumber u8, teamColour u8 (BLUE 0 / RED 1), goalColour u8 (BLUE 0 /
//   YELLOW 1), score u8, then players[11] of RobotInfo {penalty u16, secsTillUnpenalised u16}.
//
// The return packet of that era, "RGrt" version 1, 16 bytes, sent by a robot whose chest
// button was pressed (the SPL 2010 rules' manual penalise):
//     0    4 header "RGrt"
//     4    4 version (uint32) = 1
//     8    2 team   (team number)
//    10    2 player (1-based)
//    12    4 message  MANUAL_PENALISE 0, MANUAL_UNPENALISE 1, ALIVE 2
// Unsure: ALIVE may postdate 2010; we decode it but never send it. The 2010 GameController read
// return packets on its own port 3838; gamecontroller.returnport can move that.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string_view>
#include <vector>

#include "gamecontroller/Parsed.hpp"
#include "gamecontroller/Rejection.hpp"

namespace gc::v7 {

inline constexpr std::uint32_t kVersion = 7;
inline constexpr std::size_t kMaxPlayers = 11;
inline constexpr std::size_t kTeamInfoSize = 4 + kMaxPlayers * 4;  // 48
inline constexpr std::size_t kPacketSize = 20 + 2 * kTeamInfoSize;  // 116
inline constexpr std::uint8_t kTeamBlue = 0, kTeamRed = 1, kDropBall = 2;
inline constexpr std::uint8_t kGoalBlue = 0, kGoalYellow = 1;
inline constexpr std::uint8_t kMaxState = 4;           // FINISHED
inline constexpr std::uint8_t kMaxSecondaryState = 2;  // OVERTIME
inline constexpr std::uint16_t kPenaltyNone = 0;
inline constexpr std::uint16_t kPenaltyManual = 15;

struct RobotInfo {
  std::uint16_t penalty = kPenaltyNone;  // PENALTY_SPL_* 1..8, SUBSTITUTE 14, MANUAL 15
  std::uint16_t secsTillUnpenalised = 0;
  friend bool operator==(const RobotInfo&, const RobotInfo&) = default;
};

struct TeamInfo {
  std::uint8_t teamNumber = 0;
  std::uint8_t teamColour = kTeamBlue;
  std::uint8_t goalColour = kGoalBlue;
  std::uint8_t score = 0;
  std::array<RobotInfo, kMaxPlayers> players{};
  friend bool operator==(const TeamInfo&, const TeamInfo&) = default;
};

struct ControlData {
  std::uint8_t playersPerTeam = 0;
  std::uint8_t state = 0;
  std::uint8_t firstHalf = 1;
  std::uint8_t kickOffTeam = kTeamBlue;
  std::uint8_t secondaryState = 0;
  std::uint8_t dropInTeam = 0;
  std::uint16_t dropInTime = 0xFFFF;
  std::uint32_t secsRemaining = 0;
  std::array<TeamInfo, 2> teams{};
  friend bool operator==(const ControlData&, const ControlData&) = default;
};

inline constexpr std::uint32_t kReturnVersion = 1;
inline constexpr std::size_t kReturnSize = 16;
enum ReturnMessage : std::uint32_t { kManualPenalise = 0, kManualUnpenalise = 1, kAlive = 2 };

struct ReturnData {
  std::uint16_t team = 0;
  std::uint16_t player = 0;
  std::uint32_t message = kAlive;
  friend bool operator==(const ReturnData&, const ReturnData&) = default;
};

std::vector<std::uint8_t> encode(const ControlData& d);
// Checks, in this order: enough bytes for header and version, header, version, exact length,
// then the value range of every enumerated field.
Parsed<ControlData, Rejection> decode(std::span<const std::uint8_t> bytes);

std::vector<std::uint8_t> encodeReturn(const ReturnData& r);
Parsed<ReturnData, Rejection> decodeReturn(std::span<const std::uint8_t> bytes);

// PENALTY_SPL_* names of this version ("NONE", "BALL_HOLDING", ...); "UNKNOWN" otherwise.
std::string_view penaltyName(std::uint16_t penalty);

}  // namespace gc::v7
