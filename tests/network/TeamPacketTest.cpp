// Byte-exact test of the team packet layout (§3.4.2) against hand-written bytes, and every
// malformed case rejected.
#include <gtest/gtest.h>

#include <vector>

#include "DamagedPacket.hpp"
#include "transmitter/TeamPacket.hpp"
#include "transmitter/TeamTransmitter.hpp"

namespace {

using Bytes = std::vector<std::uint8_t>;

// Team 19, player 3, fallen; packet 258 at uptime 70000 ms; pose (1000, -500, 0.5), ball at
// (2000, 100) seen 120 ms ago, 1000 mm away at heading -0.5; walking.
const Bytes kPacket = {
    'R', 'S', 'T', 'M',      //  0 magic
    1,                       //  4 version
    19,                      //  5 team
    3,                       //  6 player
    0x01,                    //  7 flags: fallen
    0x02, 0x01, 0x00, 0x00,  //  8 sequence 258
    0x70, 0x11, 0x01, 0x00,  // 12 uptime 70000 ms
    0x00, 0x00, 0x7A, 0x44,  // 16 pose x 1000.0f
    0x00, 0x00, 0xFA, 0xC3,  // 20 pose y -500.0f
    0x00, 0x00, 0x00, 0x3F,  // 24 pose theta 0.5f
    0x00, 0x40, 0x1C, 0x46,  // 28 var xx 10000.0f
    0x00, 0x00, 0x00, 0x00,  // 32 var xy 0
    0x00, 0x00, 0x00, 0x00,  // 36 var xt 0
    0x00, 0x00, 0x7A, 0x44,  // 40 var yy 1000.0f
    0x00, 0x00, 0x00, 0x00,  // 44 var yt 0
    0x00, 0x00, 0x80, 0x3E,  // 48 var tt 0.25f
    0x00, 0x00, 0xFA, 0x44,  // 52 ball x 2000.0f
    0x00, 0x00, 0xC8, 0x42,  // 56 ball y 100.0f
    0x00, 0x00, 0x7A, 0x44,  // 60 ball var xx 1000.0f
    0x00, 0x00, 0x80, 0xBF,  // 64 ball var xy -1.0f
    0x00, 0x00, 0x7A, 0x44,  // 68 ball var yy 1000.0f
    0x00, 0x00, 0x7A, 0x44,  // 72 ball distance 1000.0f
    0x00, 0x00, 0x00, 0xBF,  // 76 ball heading -0.5f
    0x00, 0x00, 0xC8, 0x42,  // 80 var dd 100.0f
    0x00, 0x00, 0x00, 0x00,  // 84 var dh 0
    0x00, 0x00, 0x80, 0x3C,  // 88 var hh 0.015625f
    0x78, 0x00, 0x00, 0x00,  // 92 ball age 120 ms
    2,                       // 96 action WALK
    0, 0, 0,                 // 97 reserved
};

teamcomm::TeamPacket expected() {
  teamcomm::TeamPacket p;
  p.team = 19;
  p.player = 3;
  p.flags = teamcomm::kFlagFallen;
  p.sequence = 258;
  p.uptimeMs = 70000;
  p.pose = {1000.f, -500.f, 0.5f};
  p.poseVar = {10000.f, 0, 0, 1000.f, 0, 0.25f};
  p.ball = {2000.f, 100.f};
  p.ballVar = {1000.f, -1.f, 1000.f};
  p.ballRr = {1000.f, -0.5f};
  p.ballRrVar = {100.f, 0, 0.015625f};
  p.ballAgeMs = 120;
  p.action = ActionCommand::Body::WALK;
  return p;
}

TEST(TeamPacket, LayoutIs100Bytes) {
  EXPECT_EQ(kPacket.size(), 100u);
  EXPECT_EQ(teamcomm::kPacketSize, 100u);
}

TEST(TeamPacket, EncodesToHandWrittenBytes) { EXPECT_EQ(teamcomm::encode(expected()), kPacket); }

TEST(TeamPacket, DecodesHandWrittenBytes) {
  auto p = teamcomm::decode(kPacket);
  ASSERT_TRUE(p.ok()) << teamcomm::name(p.rejection());
  EXPECT_EQ(*p, expected());
}

TEST(TeamPacket, RejectsMalformed) {
  auto reason = [](const Bytes& b) {
    auto p = teamcomm::decode(b);
    return p.ok() ? std::string("accepted") : std::string(teamcomm::name(p.rejection()));
  };
  EXPECT_EQ(reason(Bytes(kPacket.begin(), kPacket.end() - 1)), "too_short");
  EXPECT_EQ(reason(Bytes(kPacket.begin(), kPacket.begin() + 50)), "too_short");
  EXPECT_EQ(reason(Bytes{'R', 'S'}), "too_short");
  EXPECT_EQ(reason(nettest::withExtraByte(kPacket)), "too_long");
  EXPECT_EQ(reason(nettest::withByte(kPacket, 3, 'X')), "wrong_magic");
  EXPECT_EQ(reason(nettest::withByte(kPacket, 4, 2)), "wrong_version");
  auto bad = [&](std::size_t at, std::uint8_t v) {
    Bytes b = kPacket;
    b[at] = v;
    return reason(b);
  };
  EXPECT_EQ(bad(6, 0), "bad_value");     // player 0
  EXPECT_EQ(bad(6, 21), "bad_value");    // player 21
  EXPECT_EQ(bad(7, 0x04), "bad_value");  // unknown flag
  EXPECT_EQ(bad(96, ActionCommand::Body::NUMBER_OF_ACTION_TYPES), "bad_value");
  EXPECT_EQ(bad(98, 1), "bad_value");  // reserved byte
  Bytes nan = kPacket;
  nan[18] = 0xC0;
  nan[19] = 0x7F;  // pose x NaN
  EXPECT_EQ(reason(nan), "bad_value");
  Bytes negVar = kPacket;
  negVar[31] = 0xC6;  // var xx -10000
  EXPECT_EQ(reason(negVar), "bad_value");
}

TEST(TeamPacket, MadeFromOwnState) {
  teamcomm::TeamCommConfig c;
  c.teamNumber = 19;
  c.playerNumber = 3;
  OwnState own;
  own.pose.x = 1000;
  own.pose.y = -500;
  own.pose.theta = 0.5f;
  own.pose.var = {10000.f, 0, 0, 0, 1000.f, 0, 0, 0, 0.25f};
  own.ballAbs.x = 2000;
  own.ballAbs.y = 100;
  own.ballAbs.var = {1000.f, -1.f, 0, -1.f, 1000.f, 0, 0, 0, 0};
  own.ballRr.distance = 1000;
  own.ballRr.heading = -0.5f;
  own.ballRr.var = {100.f, 0, 0, 0.015625f};
  own.ballSeenUs = 5'000'000;
  own.action = ActionCommand::Body::WALK;
  own.fallen = true;
  const auto p = teamcomm::makePacket(c, own, false, 258, 70000, 5'120'000);
  EXPECT_EQ(teamcomm::encode(p), kPacket);
  OwnState blind = own;
  blind.ballSeenUs = 0;
  EXPECT_EQ(teamcomm::makePacket(c, blind, true, 0, 0, 1).ballAgeMs, teamcomm::kBallNeverSeen);
  EXPECT_EQ(teamcomm::makePacket(c, blind, true, 0, 0, 1).flags,
            teamcomm::kFlagFallen | teamcomm::kFlagPenalised);
}

}  // namespace
