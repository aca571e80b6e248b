// Issue 21: runswift's GameController logic against a GameController that behaves as the
// official one of 2013 (GC2 1.1, protocol v7) does, played through the protocol's bytes on a
// test clock: it acts on a robot's return packet only when the message differs from the last
// one of that slot, the last one starts at 0 (MAN_PENALISE), and the teams swap slots at half
// time (gcsim::GameModel, tested in GameScriptTest.cpp). A referee's first chest press of each
// half must penalise the robot; unpenalise then penalise must work; ALIVE keeps it online.
#include <gtest/gtest.h>

#include "GameModel.hpp"
#include "gamecontroller/GameControlV18.hpp"
#include "gamecontroller/GameControlV7.hpp"
#include "gamecontroller/GameControllerCore.hpp"

namespace {

constexpr std::uint32_t kGc = 0x7F000001;

// One robot (team 19, player 2) and the GameController, stepped 10 ms at a time: the
// GameController broadcasts every 500 ms (and at once after a change), the robot ticks and
// sends what its core gives it.
struct Match {
  int version;
  gcsim::GameModel game;
  gc::GameControllerCore robot;
  rstime::Microseconds now = 0;
  rstime::Microseconds nextBroadcast = 0;
  int returns = 0;

  static gc::GameControllerConfig config(int version) {
    gc::GameControllerConfig c;
    c.version = version;
    c.teamNumber = 19;
    c.playerNumber = 2;
    return c;  // the defaults otherwise: ALIVE/status at 2 Hz, manual hold 2 s
  }
  explicit Match(int v) : version(v), robot(config(v)) {
    game.teams[0].number = 19;
    game.teams[1].number = 1;
    game.playersPerTeam = version == 7 ? 3 : 5;
    game.state = gc::GameState::Playing;
  }
  void deliver(const gc::Outgoing& o) {
    EXPECT_EQ(o.address, kGc);
    ++returns;
    if (game.applyReturn(o.bytes, version)) nextBroadcast = now;  // show the result at once
  }
  void run(double seconds) {
    const rstime::Microseconds end = now + static_cast<rstime::Microseconds>(seconds * 1e6);
    for (; now < end; now += 10'000) {
      game.advance(0.01);
      if (now >= nextBroadcast) {
        robot.onDatagram(game.encode(version), kGc, now);
        nextBroadcast = now + 500'000;
      }
      if (auto o = robot.onTick(now, nullptr)) deliver(*o);
    }
  }
  void press() {
    if (auto o = robot.onChestClick(now)) deliver(*o);
  }
  bool gcSaysPenalised() const { return game.team(19)->players[1].penalty != 0; }
  void secondHalf() {
    game.swapSlots();
    game.firstHalf = false;
  }
};

TEST(GcInterop, V7FirstPressOfEachHalfPenalises) {
  Match m(7);
  m.run(3);
  ASSERT_TRUE(m.robot.live());
  EXPECT_TRUE(m.game.online(19, 2)) << "ALIVE keeps the robot online";

  m.press();
  EXPECT_TRUE(m.robot.info().manualRequestPending);
  m.run(1);
  EXPECT_TRUE(m.gcSaysPenalised()) << "the first press of the first half";
  EXPECT_TRUE(m.robot.info().penalised);
  EXPECT_FALSE(m.robot.info().manualRequestPending);
  m.run(3);
  EXPECT_TRUE(m.robot.info().penalised) << "and it stays so (not 'playing' two seconds later)";

  m.press();  // unpenalise ...
  m.run(1);
  EXPECT_FALSE(m.gcSaysPenalised());
  EXPECT_FALSE(m.robot.info().penalised);
  m.press();  // ... then penalise again
  m.run(1);
  EXPECT_TRUE(m.gcSaysPenalised());
  EXPECT_TRUE(m.robot.info().penalised);

  // The referee unpenalises at the GameController; the next press penalises again, although
  // the robot's last request was a penalise too.
  m.game.team(19)->players[1] = gcsim::PlayerModel{};
  m.run(1);
  EXPECT_FALSE(m.robot.info().penalised);
  m.press();
  m.run(1);
  EXPECT_TRUE(m.gcSaysPenalised()) << "a penalise after a penalise";
  m.game.team(19)->players[1] = gcsim::PlayerModel{};
  m.run(1);

  m.secondHalf();
  m.run(2);
  EXPECT_TRUE(m.game.online(19, 2));
  m.press();
  m.run(1);
  EXPECT_TRUE(m.gcSaysPenalised()) << "the first press of the second half, after the slots swap";
  EXPECT_TRUE(m.robot.info().penalised);
  EXPECT_TRUE(m.game.online(19, 2));
}

// Without ALIVE (gamecontroller.statusrate 0) the 2013 GameController ignores the first press:
// what the robots did before issue 21. The model must show it, or the test above proves nothing.
TEST(GcInterop, V7WithoutAliveTheFirstPressIsLost) {
  Match m(7);
  auto c = Match::config(7);
  c.statusRateHz = 0;
  m.robot = gc::GameControllerCore(c);
  m.run(2);
  EXPECT_FALSE(m.game.online(19, 2));
  m.press();
  m.run(3);
  EXPECT_FALSE(m.gcSaysPenalised());
  EXPECT_FALSE(m.robot.info().penalised);
}

TEST(GcInterop, V18StatusPacketsKeepTheRobotOnline) {
  Match m(18);
  m.run(3);
  ASSERT_TRUE(m.robot.live());
  EXPECT_TRUE(m.game.online(19, 2));
  EXPECT_GE(m.returns, 5);  // 2 Hz for 3 s
  m.press();                // v18: the GameController decides; the button asks nothing
  m.run(1);
  EXPECT_FALSE(m.gcSaysPenalised());
  // The GameController penalises: the robot follows its packets.
  m.game.team(19)->players[1] = gcsim::PlayerModel{5, 45, true};
  m.run(1);
  EXPECT_TRUE(m.robot.info().penalised);
  m.secondHalf();
  m.run(3);
  EXPECT_TRUE(m.game.online(19, 2));
}

// No GameController heard: no return packets at all.
TEST(GcInterop, NoReturnPacketsWithoutAGameController) {
  gc::GameControllerCore robot(Match::config(7));
  for (rstime::Microseconds t = 0; t < 5'000'000; t += 10'000)
    EXPECT_FALSE(robot.onTick(t, nullptr).has_value());
}

}  // namespace
