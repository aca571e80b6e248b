// GameControllerCore with a test clock: validation counters, latching and the second
// GameController, fallback and loss, chest-button requests, v18 status packets, and what the
// robot says on state changes (§3.4.1, §6.13).
#include <gtest/gtest.h>

#include <algorithm>

#include "gamecontroller/GameControllerCore.hpp"
#include "gamecontroller/GameControlV18.hpp"
#include "gamecontroller/GameControlV7.hpp"

namespace {

using gc::Event;
using gc::GameState;
using gc::Rejection;

constexpr std::uint32_t kGc = 0x7F000064;     // 127.0.0.100
constexpr std::uint32_t kOther = 0x7F0000C8;  // 127.0.0.200
constexpr std::uint32_t kLan = 0xC0A80064;    // 192.168.0.100: off this host

gc::GameControllerConfig config(int version) {
  gc::GameControllerConfig c;
  c.version = version;
  c.teamNumber = 19;
  c.playerNumber = 2;
  c.timeoutUs = 3'000'000;
  c.manualHoldUs = 2'000'000;
  c.statusRateHz = 2.0;
  return c;
}

std::vector<std::uint8_t> v7Packet(std::uint8_t state, std::uint16_t ourPenalty = 0,
                                   std::uint8_t team = 19) {
  gc::v7::ControlData d;
  d.playersPerTeam = 3;
  d.state = state;
  d.teams[0].teamNumber = team;
  d.teams[0].players[1].penalty = ourPenalty;
  d.teams[1].teamNumber = 1;
  d.teams[1].teamColour = gc::v7::kTeamRed;
  return gc::v7::encode(d);
}

std::vector<std::uint8_t> v18Packet(std::uint8_t state) {
  gc::v18::ControlData d;
  d.playersPerTeam = 5;
  d.state = state;
  d.teams[0].teamNumber = 1;
  d.teams[1].teamNumber = 19;
  return gc::v18::encode(d);
}

std::vector<std::string> spoken(gc::GameControllerCore& core) {
  std::vector<std::string> out;
  for (const Event& e : core.takeEvents())
    if (e.kind == Event::StateChanged) out.push_back(e.text);
  return out;
}

std::size_t count(const std::vector<Event>& events, Event::Kind k) {
  return static_cast<std::size_t>(
      std::count_if(events.begin(), events.end(), [k](const Event& e) { return e.kind == k; }));
}

TEST(GcCore, FallbackUntilAGameControllerIsHeard) {
  auto c = config(7);
  c.state = GameState::Ready;
  c.ourColour = gc::TeamColour::Red;
  c.kickoffTeam = gc::TeamColour::Red;
  c.ourScore = 2;
  gc::GameControllerCore core(c);
  EXPECT_EQ(core.info().source, gc::Source::Fallback);
  EXPECT_EQ(core.info().state, GameState::Ready);
  EXPECT_EQ(core.info().ourColour, gc::TeamColour::Red);
  EXPECT_EQ(core.info().kickoff, gc::Kickoff::Us);
  EXPECT_EQ(core.info().ourScore, 2);
  EXPECT_FALSE(core.onTick(1'000'000, nullptr).has_value());
  EXPECT_EQ(core.info().source, gc::Source::Fallback);

  EXPECT_FALSE(core.onDatagram(v7Packet(3), kGc, 1'100'000).has_value());
  EXPECT_EQ(core.info().source, gc::Source::GameController);
  EXPECT_EQ(core.info().state, GameState::Playing);
  EXPECT_EQ(core.info().gameControllerAddress, kGc);
  EXPECT_EQ(spoken(core), std::vector<std::string>{"playing"});
}

TEST(GcCore, EveryMalformedCaseIsCountedAndDropped) {
  gc::GameControllerCore core(config(7));
  const auto good = v7Packet(1);
  // (Built from the range: GCC 12 reports a bogus -Warray-bounds for a copy then pop_back().)
  const std::vector<std::uint8_t> shorter(good.begin(), good.end() - 1);
  auto longer = good;
  longer.push_back(0);
  auto header = good;
  header[1] = 'X';
  auto version = good;
  version[4] = 8;
  auto value = good;
  value[9] = 42;  // state 42
  const auto otherTeam = v7Packet(1, 0, 33);
  const std::vector<std::pair<std::vector<std::uint8_t>, Rejection>> cases = {
      {shorter, Rejection::TooShort},       {longer, Rejection::TooLong},
      {header, Rejection::WrongHeader},     {version, Rejection::WrongVersion},
      {value, Rejection::BadValue},         {otherTeam, Rejection::NotOurTeam},
      {v18Packet(1), Rejection::WrongVersion}};
  for (const auto& [bytes, why] : cases) {
    auto r = core.onDatagram(bytes, kGc, 1000);
    ASSERT_TRUE(r.has_value());
    EXPECT_EQ(*r, why);
  }
  const gc::GameInfo& g = core.info();
  EXPECT_EQ(g.droppedCount(Rejection::TooShort), 1u);
  EXPECT_EQ(g.droppedCount(Rejection::TooLong), 1u);
  EXPECT_EQ(g.droppedCount(Rejection::WrongHeader), 1u);
  EXPECT_EQ(g.droppedCount(Rejection::WrongVersion), 2u);
  EXPECT_EQ(g.droppedCount(Rejection::BadValue), 1u);
  EXPECT_EQ(g.droppedCount(Rejection::NotOurTeam), 1u);
  EXPECT_EQ(g.accepted, 0u);
  // None of them latched or changed anything.
  EXPECT_FALSE(core.live());
  EXPECT_EQ(g.source, gc::Source::Fallback);
  EXPECT_EQ(g.state, GameState::Initial);
}

TEST(GcCore, SecondGameControllerIgnoredAndWarnedOnce) {
  gc::GameControllerCore core(config(7));
  ASSERT_FALSE(core.onDatagram(v7Packet(1), kGc, 1000).has_value());
  core.takeEvents();
  for (int i = 0; i < 5; ++i) {
    auto r = core.onDatagram(v7Packet(3), kOther, 2000 + i);
    ASSERT_TRUE(r.has_value());
    EXPECT_EQ(*r, Rejection::OtherGameController);
  }
  const auto events = core.takeEvents();
  EXPECT_EQ(count(events, Event::OtherGameController), 1u);
  EXPECT_EQ(count(events, Event::StateChanged), 0u);
  EXPECT_EQ(core.info().state, GameState::Ready);  // still the first GameController's
  EXPECT_EQ(core.info().droppedCount(Rejection::OtherGameController), 5u);
  EXPECT_EQ(core.info().gameControllerAddress, kGc);
  // A packet for another field's game from the other address does not count as a second GC.
  EXPECT_EQ(*core.onDatagram(v7Packet(3, 0, 44), kOther, 3000), Rejection::NotOurTeam);
}

TEST(GcCore, LossKeepsTheLastStateAndReleasesTheLatch) {
  gc::GameControllerCore core(config(7));
  ASSERT_FALSE(core.onDatagram(v7Packet(3), kGc, 1'000'000).has_value());
  core.onTick(3'900'000, nullptr);
  EXPECT_TRUE(core.live());
  core.takeEvents();
  core.onTick(4'100'001, nullptr);  // more than 3 s after the last packet
  EXPECT_FALSE(core.live());
  EXPECT_EQ(core.info().source, gc::Source::GameControllerLost);
  EXPECT_EQ(core.info().state, GameState::Playing);
  const auto events = core.takeEvents();
  EXPECT_EQ(count(events, Event::GameControllerLost), 1u);
  EXPECT_EQ(count(events, Event::StateChanged), 0u);  // nothing changed for behaviour
  // Now the other GameController may take over.
  EXPECT_FALSE(core.onDatagram(v7Packet(4), kOther, 4'200'000).has_value());
  EXPECT_EQ(core.info().gameControllerAddress, kOther);
  EXPECT_EQ(core.info().state, GameState::Finished);
}

TEST(GcCore, StateChangesAndPenaltiesAreSpokenOnce) {
  gc::GameControllerCore core(config(7));
  const rstime::Microseconds t = 1000;
  core.onDatagram(v7Packet(1), kGc, t);
  core.onDatagram(v7Packet(1), kGc, t + 1);
  core.onDatagram(v7Packet(2), kGc, t + 2);
  core.onDatagram(v7Packet(3), kGc, t + 3);
  core.onDatagram(v7Packet(3, 2), kGc, t + 4);
  core.onDatagram(v7Packet(3, 2), kGc, t + 5);
  core.onDatagram(v7Packet(3, 0), kGc, t + 6);
  core.onDatagram(v7Packet(4), kGc, t + 7);
  EXPECT_EQ(spoken(core), (std::vector<std::string>{"ready", "set", "playing", "penalised",
                                                    "playing", "finished"}));
}

TEST(GcCore, V7ChestButtonSendsManualPenaliseAndHoldsUntilConfirmed) {
  gc::GameControllerCore core(config(7));
  core.onDatagram(v7Packet(3), kGc, 1'000'000);
  core.takeEvents();

  auto out = core.onChestClick(1'100'000);
  ASSERT_TRUE(out.has_value());
  EXPECT_EQ(out->address, kGc);
  EXPECT_EQ(out->port, 3838);  // v7 return packets go to the GameController's port
  auto r = gc::v7::decodeReturn(out->bytes);
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r->team, 19);
  EXPECT_EQ(r->player, 2);
  EXPECT_EQ(r->message, gc::v7::kManualPenalise);
  // Issue 21: until the GameController's packets say so the robot is not penalised, only
  // waiting for the GameController (behaviour stands still), and says nothing yet.
  EXPECT_FALSE(core.info().penalised);
  EXPECT_TRUE(core.info().manualRequestPending);
  EXPECT_TRUE(core.info().manualRequestPenalise);
  EXPECT_TRUE(spoken(core).empty());

  // A packet sent before the GameController processed the request does not end the wait.
  core.onDatagram(v7Packet(3), kGc, 1'200'000);
  EXPECT_FALSE(core.info().penalised);
  EXPECT_TRUE(core.info().manualRequestPending);
  // The GameController confirms: now the robot is penalised and says so.
  core.onDatagram(v7Packet(3, gc::v7::kPenaltyManual), kGc, 1'500'000);
  EXPECT_TRUE(core.info().penalised);
  EXPECT_EQ(core.info().penalty, gc::v7::kPenaltyManual);
  EXPECT_FALSE(core.info().manualRequestPending);
  EXPECT_EQ(spoken(core), std::vector<std::string>{"penalised"});

  // Unpenalise.
  out = core.onChestClick(2'000'000);
  ASSERT_TRUE(out.has_value());
  EXPECT_EQ(gc::v7::decodeReturn(out->bytes)->message, gc::v7::kManualUnpenalise);
  EXPECT_TRUE(core.info().penalised);  // still, until the GameController lets us go
  EXPECT_TRUE(core.info().manualRequestPending);
  EXPECT_FALSE(core.info().manualRequestPenalise);
  core.onDatagram(v7Packet(3), kGc, 2'300'000);
  EXPECT_FALSE(core.info().penalised);
  EXPECT_FALSE(core.info().manualRequestPending);
}

TEST(GcCore, V7UnconfirmedRequestExpires) {
  gc::GameControllerCore core(config(7));
  core.onDatagram(v7Packet(3), kGc, 1'000'000);
  ASSERT_TRUE(core.onChestClick(1'000'000).has_value());
  EXPECT_TRUE(core.info().manualRequestPending);
  core.onDatagram(v7Packet(3), kGc, 2'500'000);
  EXPECT_TRUE(core.info().manualRequestPending);  // still within gamecontroller.manualhold
  EXPECT_FALSE(core.info().penalised);
  core.takeEvents();
  core.onDatagram(v7Packet(3), kGc, 3'000'001);
  EXPECT_FALSE(core.info().penalised);  // the GameController never agreed: it rules
  EXPECT_FALSE(core.info().manualRequestPending);
  EXPECT_EQ(count(core.takeEvents(), Event::ManualUnconfirmed), 1u);
}

TEST(GcCore, ButtonInterfaceWithoutGameController) {
  gc::GameControllerCore core(config(7));
  EXPECT_FALSE(core.onChestClick(1000).has_value());  // nobody to tell
  EXPECT_TRUE(core.info().penalised);
  EXPECT_EQ(core.info().state, GameState::Initial);
  EXPECT_FALSE(core.onChestClick(2000).has_value());
  EXPECT_FALSE(core.info().penalised);
  EXPECT_EQ(core.info().state, GameState::Playing);  // the SPL button interface
  EXPECT_EQ(spoken(core), (std::vector<std::string>{"penalised", "playing"}));
}

TEST(GcCore, V18ButtonIgnoredWhileTheGameControllerDecides) {
  gc::GameControllerCore core(config(18));
  core.onDatagram(v18Packet(3), kGc, 1000);
  core.takeEvents();
  EXPECT_FALSE(core.onChestClick(2000).has_value());
  EXPECT_FALSE(core.info().penalised);
  const auto events = core.takeEvents();
  EXPECT_EQ(count(events, Event::ButtonIgnored), 1u);
}

TEST(GcCore, V18StatusPacketsAtTheConfiguredRate) {
  gc::GameControllerCore core(config(18));
  OwnState own;
  own.pose.x = -1200;
  own.pose.y = 400;
  own.pose.theta = 0.25f;
  own.ballRr.distance = 1000;
  own.ballRr.heading = 0;
  own.ballSeenUs = 900'000;
  own.fallen = true;
  EXPECT_FALSE(core.onTick(500'000, &own).has_value());  // no GameController yet
  core.onDatagram(v18Packet(3), kGc, 1'000'000);
  auto out = core.onTick(1'000'000, &own);
  ASSERT_TRUE(out.has_value());
  EXPECT_EQ(out->address, kGc);
  EXPECT_EQ(out->port, 3939);
  auto r = gc::v18::decodeReturn(out->bytes);
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r->playerNum, 2);
  EXPECT_EQ(r->teamNum, 19);
  EXPECT_EQ(r->fallen, 1);
  EXPECT_FLOAT_EQ(r->pose[0], -1200.f);
  EXPECT_FLOAT_EQ(r->pose[1], 400.f);
  EXPECT_FLOAT_EQ(r->pose[2], 0.25f);
  EXPECT_NEAR(r->ballAge, 0.1f, 1e-6);
  EXPECT_NEAR(r->ball[0], 1000.f, 1e-3);
  EXPECT_NEAR(r->ball[1], 0.f, 1e-3);
  EXPECT_FALSE(core.onTick(1'400'000, &own).has_value());  // 2 Hz: next at 1.5 s
  EXPECT_TRUE(core.onTick(1'500'000, &own).has_value());
  // Without our own state the packet says "ball never seen".
  core.onDatagram(v18Packet(3), kGc, 1'900'000);
  auto bare = core.onTick(2'000'000, nullptr);
  ASSERT_TRUE(bare.has_value());
  EXPECT_FLOAT_EQ(gc::v18::decodeReturn(bare->bytes)->ballAge, -1.f);
}

TEST(GcCore, RejectsBadConfig) {
  auto c = config(7);
  c.version = 9;
  EXPECT_THROW(gc::GameControllerCore{c}, std::invalid_argument);
  c = config(7);
  c.playerNumber = 12;  // v7 has 11 players
  EXPECT_THROW(gc::GameControllerCore{c}, std::invalid_argument);
  c = config(18);
  c.playerNumber = 12;
  EXPECT_NO_THROW(gc::GameControllerCore{c});
}

// Issue 22: a workstation (network.field off) hears only its own host's GameControllers, so a
// referee on the LAN cannot steer a simulated robot; on the field every address counts.
TEST(GcCore, OffHostGameControllerNeedsTheFieldNetwork) {
  gc::GameControllerCore core(config(7));
  EXPECT_EQ(core.onDatagram(v7Packet(3), kLan, 1000), Rejection::OffHost);
  EXPECT_FALSE(core.live());
  EXPECT_EQ(core.info().state, GameState::Initial);
  EXPECT_EQ(core.info().dropped[static_cast<std::size_t>(Rejection::OffHost)], 1u);
  EXPECT_EQ(core.onDatagram(v7Packet(3), kGc, 2000), std::nullopt);
  EXPECT_TRUE(core.live());

  gc::GameControllerConfig field = config(7);
  field.fieldNetwork = true;
  gc::GameControllerCore robot(field);
  EXPECT_EQ(robot.onDatagram(v7Packet(3), kLan, 1000), std::nullopt);
  EXPECT_EQ(robot.info().state, GameState::Playing);
}

// Issue 21: ALIVE at gamecontroller.statusrate (2 Hz) while a v7 GameController is heard, none
// before; a waiting request is repeated in its place until the GameController confirms it.
TEST(GcCore, V7AliveWhileHeardAndRequestsRepeatedUntilConfirmed) {
  auto c = config(7);
  gc::GameControllerCore core(c);
  EXPECT_FALSE(core.onTick(1'000'000, nullptr).has_value());  // no GameController yet
  core.onDatagram(v7Packet(3), kGc, 1'000'000);
  std::vector<std::uint32_t> messages;
  std::vector<rstime::Microseconds> at;
  for (rstime::Microseconds t = 1'000'000; t < 3'000'000; t += 10'000) {
    if (t == 2'000'000) {
      ASSERT_TRUE(core.onChestClick(t).has_value());
    }
    if (t == 2'600'000) {
      core.onDatagram(v7Packet(3, gc::v7::kPenaltyManual), kGc, t);
    } else if (t % 300'000 == 0) {
      core.onDatagram(v7Packet(3), kGc, t);
    }
    if (auto o = core.onTick(t, nullptr)) {
      auto r = gc::v7::decodeReturn(o->bytes);
      ASSERT_TRUE(r.ok());
      EXPECT_EQ(o->address, kGc);
      EXPECT_EQ(r->team, 19);
      EXPECT_EQ(r->player, 2);
      messages.push_back(r->message);
      at.push_back(t);
    }
  }
  // 1.0, 1.5 ALIVE; 2.0 (after the click) and 2.5 the request again; 3.0 would be ALIVE.
  ASSERT_EQ(messages.size(), 4u);
  EXPECT_EQ(messages[0], gc::v7::kAlive);
  EXPECT_EQ(messages[1], gc::v7::kAlive);
  EXPECT_EQ(messages[2], gc::v7::kManualPenalise);
  EXPECT_EQ(messages[3], gc::v7::kManualPenalise);
  EXPECT_EQ(at[1] - at[0], 500'000);
  const auto after = core.onTick(3'000'000, nullptr);
  ASSERT_TRUE(after.has_value());
  EXPECT_EQ(gc::v7::decodeReturn(after->bytes)->message, gc::v7::kAlive);

  // Lost: no more return packets.
  core.onTick(6'700'000, nullptr);
  EXPECT_FALSE(core.live());
  EXPECT_FALSE(core.onTick(7'000'000, nullptr).has_value());

  c.statusRateHz = 0;
  gc::GameControllerCore quiet(c);
  quiet.onDatagram(v7Packet(3), kGc, 1'000'000);
  EXPECT_FALSE(quiet.onTick(1'000'000, nullptr).has_value());
}

// Issue 21: which goal is ours. A packet whose goal colours differ says it; the 2013
// GameController's defaults (YELLOW for both) say nothing, and gamecontroller.ourgoal decides
// (auto: the blue team's goal is blue), swapped in the second half.
TEST(GcCore, V7OurGoalFromThePacketOrTheConfig) {
  auto packet = [](std::uint8_t ourGoal, std::uint8_t theirGoal, std::uint8_t ourColour, bool firstHalf) {
    gc::v7::ControlData d;
    d.playersPerTeam = 3;
    d.state = 3;
    d.firstHalf = firstHalf ? 1 : 0;
    d.teams[0].teamNumber = 1;
    d.teams[0].teamColour = ourColour == gc::v7::kTeamBlue ? gc::v7::kTeamRed : gc::v7::kTeamBlue;
    d.teams[0].goalColour = theirGoal;
    d.teams[1].teamNumber = 19;
    d.teams[1].teamColour = ourColour;
    d.teams[1].goalColour = ourGoal;
    return gc::v7::encode(d);
  };
  using G = gc::GoalColour;
  auto ourGoal = [&](gc::GameControllerConfig c, std::vector<std::uint8_t> bytes) {
    gc::GameControllerCore core(c);
    EXPECT_EQ(core.onDatagram(bytes, kGc, 1000), std::nullopt);
    return core.info().ourGoalColour;
  };
  const auto c = config(7);
  const std::uint8_t Y = gc::v7::kGoalYellow, B = gc::v7::kGoalBlue;
  // A correctly configured GameController: the packet rules, whatever the config says.
  EXPECT_EQ(ourGoal(c, packet(Y, B, gc::v7::kTeamBlue, true)), G::Yellow);
  EXPECT_EQ(ourGoal(c, packet(B, Y, gc::v7::kTeamRed, true)), G::Blue);
  auto yellow = c;
  yellow.ourGoal = gc::GameControllerConfig::OurGoal::Yellow;
  EXPECT_EQ(ourGoal(yellow, packet(B, Y, gc::v7::kTeamBlue, true)), G::Blue);
  // The 2013 defaults: both YELLOW.
  EXPECT_EQ(ourGoal(c, packet(Y, Y, gc::v7::kTeamBlue, true)), G::Blue);
  EXPECT_EQ(ourGoal(c, packet(Y, Y, gc::v7::kTeamBlue, false)), G::Yellow);
  EXPECT_EQ(ourGoal(c, packet(Y, Y, gc::v7::kTeamRed, true)), G::Yellow);
  EXPECT_EQ(ourGoal(yellow, packet(Y, Y, gc::v7::kTeamBlue, true)), G::Yellow);
  EXPECT_EQ(ourGoal(yellow, packet(Y, Y, gc::v7::kTeamBlue, false)), G::Blue);
}

// Issue 20: the protocol has no authentication; gamecontroller.accept limits who is heard.
TEST(GcCore, OnlyTheAcceptedSubnetIsHeard) {
  auto c = config(7);
  const auto [address, mask] = gc::parseSubnet("127.0.0.96/28", "gamecontroller.accept");
  c.acceptAddress = address;
  c.acceptMask = mask;
  gc::GameControllerCore core(c);
  EXPECT_EQ(core.onDatagram(v7Packet(3), kOther, 1000), Rejection::NotAccepted);  // 127.0.0.200
  EXPECT_FALSE(core.live());
  EXPECT_EQ(core.onDatagram(v7Packet(3), kGc, 2000), std::nullopt);  // 127.0.0.100
  EXPECT_TRUE(core.live());
  EXPECT_EQ(core.info().droppedCount(Rejection::NotAccepted), 1u);
}

}  // namespace
