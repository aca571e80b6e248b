// Byte-exact tests of the v18 RoboCupGameControlData and "RGrt" v4 status layouts against
// hand-written bytes, and every malformed case rejected.
#include <gtest/gtest.h>

#include <vector>

#include "DamagedPacket.hpp"
#include "gamecontroller/GameControlV18.hpp"
#include "gamecontroller/GameInterpreter.hpp"

namespace {

using Bytes = std::vector<std::uint8_t>;

// PLAYING, second half, a kick-in for team 1; team 1 (red field players, black goalkeeper)
// has player 4 ILLEGAL_POSITION for 12 s; team 19 (blue, yellow goalkeeper, 3 goals, shots
// 0b101) has player 2 PLAYER_PUSHING for 45 s and player 5 SUBSTITUTE.
const Bytes kPacket = {
    'R', 'G', 'm', 'e',  //  0 header
    18,                  //  4 version
    0x2A,                //  5 packetNumber 42
    5,                   //  6 playersPerTeam
    1,                   //  7 competitionPhase PLAYOFF
    0,                   //  8 competitionType
    0,                   //  9 gamePhase NORMAL
    3,                   // 10 state PLAYING
    4,                   // 11 setPlay KICK_IN
    0,                   // 12 firstHalf (second half)
    1,                   // 13 kickingTeam 1
    0x2C, 0x01,          // 14 secsRemaining 300
    0x19, 0x00,          // 16 secondaryTime 25
    // 18 teams[0]
    1, 1, 3, 1, 0, 0,    // team 1, RED, BLACK goalkeeper, goalkeeper 1, score 0, penaltyShot 0
    0x00, 0x00,          // singleShots
    0x4C, 0x04,          // messageBudget 1100
    0, 0,  0, 0,  0, 0,  5, 12,  0, 0,          // players 1..5 (4: ILLEGAL_POSITION, 12 s)
    0, 0,  0, 0,  0, 0,  0, 0,  0, 0,           // 6..10
    0, 0,  0, 0,  0, 0,  0, 0,  0, 0,           // 11..15
    0, 0,  0, 0,  0, 0,  0, 0,  0, 0,           // 16..20
    // 68 teams[1]
    19, 0, 2, 1, 3, 0,   // team 19, BLUE, YELLOW goalkeeper, goalkeeper 1, score 3, penaltyShot 0
    0x05, 0x00,          // singleShots 0b101
    0xB0, 0x04,          // messageBudget 1200
    0, 0,  2, 45,  0, 0,  0, 0,  14, 0,         // players 1..5 (2: PUSHING 45 s, 5: SUBSTITUTE)
    0, 0,  0, 0,  0, 0,  0, 0,  0, 0,
    0, 0,  0, 0,  0, 0,  0, 0,  0, 0,
    0, 0,  0, 0,  0, 0,  0, 0,  0, 0,
};

gc::v18::ControlData expected() {
  gc::v18::ControlData d;
  d.packetNumber = 42;
  d.playersPerTeam = 5;
  d.competitionPhase = 1;
  d.competitionType = 0;
  d.gamePhase = 0;
  d.state = 3;
  d.setPlay = 4;
  d.firstHalf = 0;
  d.kickingTeam = 1;
  d.secsRemaining = 300;
  d.secondaryTime = 25;
  auto& a = d.teams[0];
  a.teamNumber = 1;
  a.fieldPlayerColour = 1;
  a.goalkeeperColour = 3;
  a.goalkeeper = 1;
  a.messageBudget = 1100;
  a.players[3] = {5, 12};
  auto& b = d.teams[1];
  b.teamNumber = 19;
  b.fieldPlayerColour = 0;
  b.goalkeeperColour = 2;
  b.goalkeeper = 1;
  b.score = 3;
  b.singleShots = 5;
  b.messageBudget = 1200;
  b.players[1] = {2, 45};
  b.players[4] = {gc::v18::kPenaltySubstitute, 0};
  return d;
}

TEST(GcV18Codec, LayoutIs118Bytes) {
  EXPECT_EQ(kPacket.size(), 118u);
  EXPECT_EQ(gc::v18::kPacketSize, 118u);
}

TEST(GcV18Codec, DecodesHandWrittenBytes) {
  auto d = gc::v18::decode(kPacket);
  ASSERT_TRUE(d.ok()) << gc::name(d.rejection());
  EXPECT_EQ(*d, expected());
}

TEST(GcV18Codec, EncodesToHandWrittenBytes) { EXPECT_EQ(gc::v18::encode(expected()), kPacket); }

TEST(GcV18Codec, NegativeSecondsAreSigned) {
  auto d = expected();
  d.secsRemaining = -5;  // overtime shows negative time
  const Bytes b = gc::v18::encode(d);
  EXPECT_EQ(b[14], 0xFB);
  EXPECT_EQ(b[15], 0xFF);
  EXPECT_EQ(gc::v18::decode(b)->secsRemaining, -5);
}

TEST(GcV18Codec, InterpretsForOurTeam) {
  auto g = gc::parseGamePacket(18, kPacket, 19, 2);
  ASSERT_TRUE(g.ok());
  EXPECT_EQ(g->protocolVersion, 18);
  EXPECT_EQ(g->state, gc::GameState::Playing);
  EXPECT_EQ(g->setPlay, gc::SetPlay::KickIn);
  EXPECT_FALSE(g->setPlayOurs);
  EXPECT_EQ(g->kickoff, gc::Kickoff::Them);
  EXPECT_FALSE(g->firstHalf);
  EXPECT_EQ(g->ourColour, gc::TeamColour::Blue);
  EXPECT_EQ(g->opponentColour, gc::TeamColour::Red);
  EXPECT_EQ(g->ourGoalColour, gc::GoalColour::None);
  EXPECT_EQ(g->ourScore, 3);
  EXPECT_EQ(g->opponentScore, 0);
  EXPECT_EQ(g->secsRemaining, 300);
  EXPECT_EQ(g->secondaryTime, 25);
  EXPECT_EQ(g->messageBudget, 1200);
  EXPECT_EQ(g->goalkeeper, 1);
  EXPECT_EQ(g->packetNumber, 42);
  EXPECT_TRUE(g->penalised);
  EXPECT_EQ(gc::penaltyName(18, g->penalty), "PLAYER_PUSHING");
  EXPECT_EQ(g->secsTillUnpenalised, 45);

  auto substitute = gc::parseGamePacket(18, kPacket, 19, 5);
  ASSERT_TRUE(substitute.ok());
  EXPECT_TRUE(substitute->penalised);  // a substitute must not play

  auto them = gc::parseGamePacket(18, kPacket, 1, 4);
  ASSERT_TRUE(them.ok());
  EXPECT_TRUE(them->setPlayOurs);
  EXPECT_EQ(them->kickoff, gc::Kickoff::Us);
  EXPECT_EQ(gc::penaltyName(18, them->penalty), "ILLEGAL_POSITION");
}

TEST(GcV18Codec, RejectsMalformed) {
  auto reason = [](const Bytes& b) {
    auto d = gc::v18::decode(b);
    return d.ok() ? std::string("accepted") : std::string(gc::name(d.rejection()));
  };
  EXPECT_EQ(reason(Bytes(kPacket.begin(), kPacket.end() - 1)), "too_short");
  EXPECT_EQ(reason(Bytes(kPacket.begin(), kPacket.begin() + 4)), "too_short");
  EXPECT_EQ(reason(nettest::withExtraByte(kPacket)), "too_long");
  EXPECT_EQ(reason(nettest::withByte(kPacket, 0, 'r')), "wrong_header");
  Bytes version = kPacket;
  version[4] = 17;
  EXPECT_EQ(reason(version), "wrong_version");
  // playersPerTeam, competitionPhase, gamePhase, state, setPlay, firstHalf, a colour, goalkeeper
  for (std::size_t at : {6u, 7u, 9u, 10u, 11u, 12u, 19u, 20u, 21u, 70u}) {
    Bytes bad = kPacket;
    bad[at] = 0x63;
    EXPECT_EQ(reason(bad), "bad_value") << "byte " << at;
  }
  EXPECT_EQ(gc::parseGamePacket(18, kPacket, 7, 2).rejection(), gc::Rejection::NotOurTeam);
  // A v7 receiver names a v18 packet as the wrong version, not as the wrong length.
  EXPECT_EQ(gc::parseGamePacket(7, kPacket, 19, 2).rejection(), gc::Rejection::WrongVersion);
}

// "RGrt" v4: player 2, team 19, not fallen, pose (100 mm, -200 mm, 1 rad), ball seen 0.5 s ago
// at (300 mm, 50 mm).
const Bytes kStatus = {
    'R', 'G', 'r', 't', 4, 2, 19, 0,
    0x00, 0x00, 0xC8, 0x42,  // 100.0f
    0x00, 0x00, 0x48, 0xC3,  // -200.0f
    0x00, 0x00, 0x80, 0x3F,  // 1.0f
    0x00, 0x00, 0x00, 0x3F,  // ballAge 0.5f
    0x00, 0x00, 0x96, 0x43,  // 300.0f
    0x00, 0x00, 0x48, 0x42,  // 50.0f
};

TEST(GcV18Codec, StatusPacketByteExact) {
  gc::v18::ReturnData r;
  r.playerNum = 2;
  r.teamNum = 19;
  r.fallen = 0;
  r.pose = {100.f, -200.f, 1.f};
  r.ballAge = 0.5f;
  r.ball = {300.f, 50.f};
  EXPECT_EQ(gc::v18::encodeReturn(r), kStatus);
  auto back = gc::v18::decodeReturn(kStatus);
  ASSERT_TRUE(back.ok());
  EXPECT_EQ(*back, r);

  Bytes nan = kStatus;
  nan[10] = 0xC0;
  nan[11] = 0x7F;  // pose x = NaN
  EXPECT_EQ(gc::v18::decodeReturn(nan).rejection(), gc::Rejection::BadValue);
  Bytes fallen = kStatus;
  fallen[7] = 2;
  EXPECT_EQ(gc::v18::decodeReturn(fallen).rejection(), gc::Rejection::BadValue);
  Bytes v3 = kStatus;
  v3[4] = 3;
  EXPECT_EQ(gc::v18::decodeReturn(v3).rejection(), gc::Rejection::WrongVersion);
  EXPECT_EQ(gc::v18::decodeReturn(Bytes(kStatus.begin(), kStatus.end() - 4)).rejection(),
            gc::Rejection::TooShort);
}

}  // namespace
