// Byte-exact tests of the v7 RoboCupGameControlData and "RGrt" v1 layouts (§3.4.1, digest
// §1.3.8) against hand-written bytes, and every malformed case rejected.
#include <gtest/gtest.h>

#include <vector>

#include "DamagedPacket.hpp"
#include "gamecontroller/GameControlV7.hpp"
#include "gamecontroller/GameInterpreter.hpp"

namespace {

using Bytes = std::vector<std::uint8_t>;

// A PLAYING packet: team 19 (blue, 2 goals, player 2 pushing with 27 s to go) against team 1
// (red, 1 goal, player 1 manually penalised), red kicks off, 431 s left.
const Bytes kPacket = {
    'R', 'G', 'm', 'e',      //  0 header
    0x07, 0x00, 0x00, 0x00,  //  4 version 7 (uint32)
    3,                       //  8 playersPerTeam
    3,                       //  9 state PLAYING
    1,                       // 10 firstHalf
    1,                       // 11 kickOffTeam TEAM_RED
    0,                       // 12 secondaryState NORMAL
    0,                       // 13 dropInTeam
    0x02, 0x01,              // 14 dropInTime 0x0102 = 258 s
    0xAF, 0x01, 0x00, 0x00,  // 16 secsRemaining 431
    // 20 teams[0]
    19, 0, 0, 2,             // teamNumber 19, TEAM_BLUE, GOAL_BLUE, score 2
    0, 0, 0, 0,              // player 1
    2, 0, 27, 0,             // player 2: PLAYER_PUSHING, 27 s
    0, 0, 0, 0,  0, 0, 0, 0,  0, 0, 0, 0,  0, 0, 0, 0,  0, 0, 0, 0,  // players 3..7
    0, 0, 0, 0,  0, 0, 0, 0,  0, 0, 0, 0,  0, 0, 0, 0,               // players 8..11
    // 68 teams[1]
    1, 1, 1, 1,              // teamNumber 1, TEAM_RED, GOAL_YELLOW, score 1
    15, 0, 0, 0,             // player 1: PENALTY_MANUAL
    0, 0, 0, 0,  0, 0, 0, 0,  0, 0, 0, 0,  0, 0, 0, 0,  0, 0, 0, 0,  // players 2..6
    0, 0, 0, 0,  0, 0, 0, 0,  0, 0, 0, 0,  0, 0, 0, 0,  0, 0, 0, 0,  // players 7..11
};

gc::v7::ControlData expected() {
  gc::v7::ControlData d;
  d.playersPerTeam = 3;
  d.state = 3;
  d.firstHalf = 1;
  d.kickOffTeam = gc::v7::kTeamRed;
  d.secondaryState = 0;
  d.dropInTeam = 0;
  d.dropInTime = 258;
  d.secsRemaining = 431;
  d.teams[0].teamNumber = 19;
  d.teams[0].teamColour = gc::v7::kTeamBlue;
  d.teams[0].goalColour = gc::v7::kGoalBlue;
  d.teams[0].score = 2;
  d.teams[0].players[1] = {2, 27};
  d.teams[1].teamNumber = 1;
  d.teams[1].teamColour = gc::v7::kTeamRed;
  d.teams[1].goalColour = gc::v7::kGoalYellow;
  d.teams[1].score = 1;
  d.teams[1].players[0] = {gc::v7::kPenaltyManual, 0};
  return d;
}

TEST(GcV7Codec, LayoutIs116Bytes) {
  EXPECT_EQ(kPacket.size(), 116u);
  EXPECT_EQ(gc::v7::kPacketSize, 116u);
}

TEST(GcV7Codec, DecodesHandWrittenBytes) {
  auto d = gc::v7::decode(kPacket);
  ASSERT_TRUE(d.ok()) << gc::name(d.rejection());
  EXPECT_EQ(*d, expected());
  EXPECT_EQ(d->dropInTime, 258);
  EXPECT_EQ(d->teams[0].players[1].secsTillUnpenalised, 27);
}

TEST(GcV7Codec, EncodesToHandWrittenBytes) { EXPECT_EQ(gc::v7::encode(expected()), kPacket); }

TEST(GcV7Codec, InterpretsForEachTeam) {
  auto us = gc::parseGamePacket(7, kPacket, 19, 2);
  ASSERT_TRUE(us.ok());
  EXPECT_EQ(us->state, gc::GameState::Playing);
  EXPECT_EQ(us->ourColour, gc::TeamColour::Blue);
  EXPECT_EQ(us->ourGoalColour, gc::GoalColour::Blue);
  EXPECT_EQ(us->kickoff, gc::Kickoff::Them);
  EXPECT_EQ(us->ourScore, 2);
  EXPECT_EQ(us->opponentScore, 1);
  EXPECT_EQ(us->opponentTeam, 1);
  EXPECT_TRUE(us->penalised);
  EXPECT_EQ(us->penalty, 2);
  EXPECT_EQ(gc::penaltyName(7, us->penalty), "PLAYER_PUSHING");
  EXPECT_EQ(us->secsTillUnpenalised, 27);
  EXPECT_EQ(us->secsRemaining, 431);

  auto them = gc::parseGamePacket(7, kPacket, 1, 1);
  ASSERT_TRUE(them.ok());
  EXPECT_EQ(them->ourColour, gc::TeamColour::Red);
  EXPECT_EQ(them->ourGoalColour, gc::GoalColour::Yellow);
  EXPECT_EQ(them->kickoff, gc::Kickoff::Us);
  EXPECT_TRUE(them->penalised);
  EXPECT_EQ(them->penalty, gc::v7::kPenaltyManual);

  auto other = gc::parseGamePacket(7, kPacket, 19, 1);
  ASSERT_TRUE(other.ok());
  EXPECT_FALSE(other->penalised);
}

TEST(GcV7Codec, RejectsMalformed) {
  auto reason = [](const Bytes& b) {
    auto d = gc::v7::decode(b);
    return d.ok() ? std::string("accepted") : std::string(gc::name(d.rejection()));
  };
  EXPECT_EQ(reason(Bytes(kPacket.begin(), kPacket.end() - 1)), "too_short");
  EXPECT_EQ(reason(Bytes(kPacket.begin(), kPacket.begin() + 7)), "too_short");
  EXPECT_EQ(reason(Bytes{}), "too_short");
  EXPECT_EQ(reason(nettest::withExtraByte(kPacket)), "too_long");
  EXPECT_EQ(reason(nettest::withByte(kPacket, 3, 'x')), "wrong_header");
  Bytes version = kPacket;
  version[4] = 6;
  EXPECT_EQ(reason(version), "wrong_version");
  version = kPacket;
  version[7] = 1;  // 0x01000007: the upper bytes of the uint32 count too
  EXPECT_EQ(reason(version), "wrong_version");
  for (std::size_t at : {8u, 9u, 10u, 11u, 12u, 13u, 21u, 22u, 69u, 70u}) {
    Bytes bad = kPacket;
    bad[at] = 0x77;
    EXPECT_EQ(reason(bad), "bad_value") << "byte " << at;
  }
  EXPECT_EQ(gc::parseGamePacket(7, kPacket, 5, 2).rejection(), gc::Rejection::NotOurTeam);
}

// "RGrt" v1: team 19 (uint16), player 2 (uint16), MANUAL_UNPENALISE (uint32).
const Bytes kReturn = {'R', 'G', 'r', 't', 0x01, 0x00, 0x00, 0x00,
                       19,  0x00, 2,   0x00, 0x01, 0x00, 0x00, 0x00};

TEST(GcV7Codec, ReturnPacketByteExact) {
  gc::v7::ReturnData r{19, 2, gc::v7::kManualUnpenalise};
  EXPECT_EQ(gc::v7::encodeReturn(r), kReturn);
  auto back = gc::v7::decodeReturn(kReturn);
  ASSERT_TRUE(back.ok());
  EXPECT_EQ(*back, r);

  Bytes b = kReturn;
  b[12] = 3;  // no such message
  EXPECT_EQ(gc::v7::decodeReturn(b).rejection(), gc::Rejection::BadValue);
  b = kReturn;
  b[10] = 0;  // player 0
  EXPECT_EQ(gc::v7::decodeReturn(b).rejection(), gc::Rejection::BadValue);
  EXPECT_EQ(gc::v7::decodeReturn(Bytes(kReturn.begin(), kReturn.end() - 1)).rejection(),
            gc::Rejection::TooShort);
  b = kReturn;
  b.push_back(0);
  EXPECT_EQ(gc::v7::decodeReturn(b).rejection(), gc::Rejection::TooLong);
  b = kReturn;
  b[3] = 'e';
  EXPECT_EQ(gc::v7::decodeReturn(b).rejection(), gc::Rejection::WrongHeader);
}

TEST(GcV7Codec, SniffsVersion) {
  EXPECT_EQ(gc::sniffVersion(kPacket), 7);
  Bytes b = kPacket;
  b[0] = 'X';
  EXPECT_EQ(gc::sniffVersion(b), 0);
}

}  // namespace
