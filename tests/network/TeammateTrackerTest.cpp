// TeammateTracker with a test clock: what is taken, what is dropped and why, and how
// team-mates age out (§3.4.2). The loopback test exercises the same through real sockets.
#include <gtest/gtest.h>

#include "receiver/TeammateTracker.hpp"

namespace {

using teamcomm::Rejection;

constexpr rstime::Microseconds kSecond = 1'000'000;

teamcomm::TeamCommConfig config() {
  teamcomm::TeamCommConfig c;
  c.teamNumber = 19;
  c.playerNumber = 2;
  c.players = 3;
  c.timeoutUs = 2 * kSecond;
  return c;
}

std::vector<std::uint8_t> packet(std::uint8_t player, std::uint32_t seq, std::uint32_t uptimeMs,
                                 std::uint8_t team = 19) {
  teamcomm::TeamPacket p;
  p.team = team;
  p.player = player;
  p.sequence = seq;
  p.uptimeMs = uptimeMs;
  p.pose = {static_cast<float>(seq), 0, 0};
  p.ballAgeMs = 100;
  return teamcomm::encode(p);
}

std::optional<Rejection> feed(teamcomm::TeammateTracker& t, const std::vector<std::uint8_t>& b,
                              rstime::Microseconds now) {
  return t.onDatagram(b, now);
}

TEST(TeammateTracker, TakesTeamMatesDropsEveryoneElse) {
  teamcomm::TeammateTracker t(config());
  const rstime::Microseconds now = 10 * kSecond;
  EXPECT_FALSE(feed(t, packet(1, 0, 5000), now));
  EXPECT_EQ(feed(t, packet(2, 0, 5000), now), Rejection::OwnPacket);
  EXPECT_EQ(feed(t, packet(3, 0, 5000, 7), now), Rejection::OtherTeam);
  EXPECT_EQ(feed(t, packet(4, 0, 5000), now), Rejection::NoSuchPlayer);
  auto truncated = packet(3, 0, 5000);
  truncated.resize(60);
  EXPECT_EQ(feed(t, truncated, now), Rejection::TooShort);
  auto garbage = packet(3, 0, 5000);
  garbage[0] = 'X';
  EXPECT_EQ(feed(t, garbage, now), Rejection::WrongMagic);
  const auto& d = t.data();
  EXPECT_EQ(d.accepted, 1u);
  EXPECT_TRUE(d.mates[1].present);
  EXPECT_FALSE(d.mates[2].present);
  EXPECT_FALSE(d.mates[3].present);
  EXPECT_EQ(d.droppedCount(Rejection::OwnPacket), 1u);
  EXPECT_EQ(d.droppedCount(Rejection::OtherTeam), 1u);
  EXPECT_EQ(d.droppedCount(Rejection::NoSuchPlayer), 1u);
  EXPECT_EQ(d.droppedCount(Rejection::TooShort), 1u);
  EXPECT_EQ(d.droppedCount(Rejection::WrongMagic), 1u);
}

TEST(TeammateTracker, LossDuplicatesAndReordering) {
  teamcomm::TeammateTracker t(config());
  rstime::Microseconds now = 10 * kSecond;
  EXPECT_FALSE(feed(t, packet(1, 0, 1000), now));
  now += 200'000;
  EXPECT_FALSE(feed(t, packet(1, 1, 1200), now));
  EXPECT_EQ(feed(t, packet(1, 1, 1200), now + 10), Rejection::Duplicate);
  now += 600'000;  // packets 2 and 3 lost
  EXPECT_FALSE(feed(t, packet(1, 4, 1800), now));
  EXPECT_EQ(feed(t, packet(1, 3, 1600), now + 1000), Rejection::Old);  // arrived after 4
  const auto& m = t.data().mates[1];
  EXPECT_EQ(m.accepted, 3u);
  EXPECT_EQ(m.lost, 2u);
  EXPECT_EQ(m.duplicates, 1u);
  EXPECT_EQ(m.old, 1u);
  EXPECT_EQ(m.packet.sequence, 4u);
  EXPECT_FLOAT_EQ(m.packet.pose[0], 4.f);
}

TEST(TeammateTracker, DelayIsMeasuredAgainstTheFastestPath) {
  teamcomm::TeammateTracker t(config());
  const rstime::Microseconds t0 = 10 * kSecond;
  EXPECT_FALSE(feed(t, packet(1, 0, 1000), t0));
  // Sent 200 ms later but 300 ms late in arriving: its data is 300 ms old on arrival.
  EXPECT_FALSE(feed(t, packet(1, 1, 1200), t0 + 500'000));
  const auto& m = t.data().mates[1];
  // (within the 200 ppm the clock estimate relaxes by, to follow drift)
  EXPECT_NEAR(static_cast<double>(m.ageUs(t0 + 500'000)), 300'000, 1000);
  EXPECT_NEAR(static_cast<double>(m.ballAgeUs(t0 + 500'000)), 400'000, 1000);  // seen 100 ms before sending
  // Sent at uptime 1400 ms but arriving 2.5 s late: older than receiver.timeout, dropped.
  EXPECT_EQ(feed(t, packet(1, 2, 1400), t0 + 400'000 + 2'500'000), Rejection::Late);
  EXPECT_EQ(m.late, 1u);
}

TEST(TeammateTracker, AgesOutAndRecognisesRestarts) {
  teamcomm::TeammateTracker t(config());
  rstime::Microseconds now = 10 * kSecond;
  for (std::uint32_t i = 0; i < 5; ++i, now += 200'000) ASSERT_FALSE(feed(t, packet(3, i, 60000 + 200 * i), now));
  EXPECT_TRUE(t.data().mates[3].present);
  // The last packet went out 200 ms before `now`.
  t.age(now + 1'700'000);
  EXPECT_TRUE(t.data().mates[3].present);
  t.age(now + 1'900'000);
  EXPECT_FALSE(t.data().mates[3].present);

  // A stray packet from long ago, delivered now, is still recognised as late.
  now += 5 * kSecond;
  EXPECT_EQ(feed(t, packet(3, 1, 60200), now), Rejection::Late);
  EXPECT_FALSE(t.data().mates[3].present);

  // The team-mate restarted: uptime back near zero, sequence from 0. Three in a row and it is
  // taken again.
  EXPECT_EQ(feed(t, packet(3, 0, 3000), now + 100'000), Rejection::Late);
  EXPECT_EQ(feed(t, packet(3, 1, 3200), now + 300'000), Rejection::Late);
  EXPECT_FALSE(feed(t, packet(3, 2, 3400), now + 500'000));
  EXPECT_TRUE(t.data().mates[3].present);
  EXPECT_EQ(t.data().mates[3].ageUs(now + 500'000), 0);
  EXPECT_FALSE(feed(t, packet(3, 3, 3600), now + 700'000));
}

TEST(TeammateTracker, TransmitterModuleRestartKeepsOrderByUptime) {
  teamcomm::TeammateTracker t(config());
  rstime::Microseconds now = 10 * kSecond;
  EXPECT_FALSE(feed(t, packet(1, 500, 100000), now));
  // The transmitter module was rebuilt (sequence from 0) but the process kept running.
  EXPECT_FALSE(feed(t, packet(1, 0, 100200), now + 200'000));
  EXPECT_EQ(t.data().mates[1].lost, 0u);
  EXPECT_EQ(t.data().mates[1].accepted, 2u);
}

}  // namespace
