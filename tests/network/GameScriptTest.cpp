// gc_sender's game scripts and game model: parsing, errors with file and line, the clock and
// penalties, encoding for both versions, and v7 return packets acting on the game.
#include <gtest/gtest.h>

#include "../support/ErrorText.hpp"
#include "GameScript.hpp"
#include "gamecontroller/GameControlV18.hpp"
#include "gamecontroller/GameControlV7.hpp"
#include "gamecontroller/GameInterpreter.hpp"

namespace {

using gcsim::ScriptCommand;

std::string error(const std::string& text) {
  return testsupport::errorText<gcsim::ScriptError>([&] { gcsim::parseGameScript(text, "g.gcs"); }, "no error");
}

gcsim::GameModel play(const gcsim::GameScript& s, double untilS) {
  gcsim::GameModel g;
  double t = 0;
  for (const auto& e : s.events) {
    if (e.atS > untilS) break;
    g.advance(e.atS - t);
    t = e.atS;
    gcsim::apply(e.command, g);
  }
  g.advance(untilS - t);
  return g;
}

TEST(GameScript, ParsesTimesAndCommands) {
  const auto s = gcsim::parseGameScript(
      "# comment\nteams 19 1\nplayers 3   # trailing comment\n\nat 5 state READY\nwait 2.5\n"
      "state SET\nat 10\nstate PLAYING\npenalise 19 2 PLAYER_PUSHING 30\nsetplay KICK_IN 1\n"
      "kickoff DROPBALL\nend\n",
      "g.gcs");
  ASSERT_EQ(s.events.size(), 9u);
  EXPECT_EQ(s.events[0].command.kind, ScriptCommand::Teams);
  EXPECT_EQ(s.events[2].atS, 5.0);
  EXPECT_EQ(s.events[3].atS, 7.5);
  EXPECT_EQ(s.events[3].command.state, gc::GameState::Set);
  EXPECT_EQ(s.events[4].atS, 10.0);
  EXPECT_EQ(s.events[5].command.penalty, "PLAYER_PUSHING");
  EXPECT_EQ(s.events[5].command.number, -1);  // until resolved for a version
  EXPECT_EQ(s.events[5].command.seconds, 30.0);
  EXPECT_EQ(s.events[5].line, 10);
  EXPECT_EQ(s.events[6].command.setPlay, gc::SetPlay::KickIn);
  EXPECT_TRUE(s.events[7].command.flag);
  EXPECT_EQ(s.events[8].command.kind, ScriptCommand::End);
}

TEST(GameScript, ErrorsNameFileAndLine) {
  EXPECT_EQ(error("teams 19 1\nstate PLAYNG\n"), "g.gcs:2: unknown state 'PLAYNG'");
  EXPECT_EQ(error("goal 19\n"), "g.gcs:1: team 19 is not one of the 'teams' of this script");
  EXPECT_EQ(error("teams 19 1\nat 5 state SET\nat 4 state READY\n"),
            "g.gcs:3: time 4 s is before the previous command's");
  EXPECT_EQ(error("teams 19 19\n"), "g.gcs:1: the two teams must have different numbers");
  EXPECT_EQ(error("teams 19 1\npenalise 19 21 PLAYER_PUSHING\n"), "g.gcs:2: player 21 is outside 1..20");
  EXPECT_EQ(error("teams 19 1\npenalise 19 2 SNEEZING\n"),
            "g.gcs:2: 'SNEEZING' is not a penalty (a name or 1..255)");
  EXPECT_EQ(error("teams 19 1\nsetplay CORNER_KICK\n"), "g.gcs:2: a set play needs the team that takes it");
  EXPECT_EQ(error("teams 19 1\nhalf third\n"), "g.gcs:2: half is 'first' or 'second', not 'third'");
  EXPECT_EQ(error("wait -1\n"), "g.gcs:1: wait '-1' is not a number of seconds in 0..1000000");
  EXPECT_EQ(error("dance\n"), "g.gcs:1: unknown command 'dance'");
  EXPECT_EQ(error("end\nstate READY\n"), "g.gcs:2: nothing may follow 'end'");
  EXPECT_EQ(error("teams 19 x\n"), "g.gcs:1: team 'x' is not a whole number");
  EXPECT_EQ(error("state\n"), "g.gcs:1: usage: state INITIAL|READY|SET|PLAYING|FINISHED|STANDBY");
}

TEST(GameScript, PenaltyNamesResolvePerVersion) {
  auto s = gcsim::parseGameScript("teams 19 1\npenalise 19 2 BALL_HOLDING\npenalise 1 1 9 5\n", "g.gcs");
  EXPECT_EQ(s.events[2].command.number, 9);  // numbers pass through
  auto v7 = s;
  gcsim::resolvePenalties(v7, 7);
  EXPECT_EQ(v7.events[1].command.number, 1);
  try {
    gcsim::resolvePenalties(s, 18);
    FAIL() << "BALL_HOLDING is not a v18 penalty";
  } catch (const gcsim::ScriptError& e) {
    EXPECT_STREQ(e.what(), "g.gcs:2: penalty 'BALL_HOLDING' does not exist in version 18");
  }
}

TEST(GameScript, MissingFileIsAnError) {
  EXPECT_THROW(gcsim::loadGameScript("/nonexistent/x.gcs"), gcsim::ScriptError);
}

TEST(GameModel, ClockRunsOnlyWhilePlayingAndPenaltiesExpire) {
  auto s = gcsim::parseGameScript(
      "teams 19 1\nsecs 600\nstate READY\nat 10 state PLAYING\npenalise 19 2 PLAYER_PUSHING 30\n"
      "penalise 1 1 MANUAL\nat 50 state SET\n",
      "g.gcs");
  gcsim::resolvePenalties(s, 7);
  auto g = play(s, 9);
  EXPECT_DOUBLE_EQ(g.secsRemaining, 600);
  g = play(s, 25);
  EXPECT_DOUBLE_EQ(g.secsRemaining, 585);
  EXPECT_EQ(g.team(19)->players[1].penalty, 2);
  EXPECT_DOUBLE_EQ(g.team(19)->players[1].secsTillUnpenalised, 15);
  g = play(s, 41);
  EXPECT_EQ(g.team(19)->players[1].penalty, 0);  // 30 s are over
  EXPECT_EQ(g.team(1)->players[0].penalty, 15);  // untimed: until unpenalised
  g = play(s, 70);
  EXPECT_DOUBLE_EQ(g.secsRemaining, 560);  // stopped at SET after 40 s of PLAYING
}

TEST(GameModel, EncodesWhatTheRobotReads) {
  const auto parsed = gcsim::parseGameScript(
      "teams 19 1\nplayers 3\nkickoff 1\nstate PLAYING\ngoal 19\ngoal 19\ngoal 1\n"
      "penalise 19 3 REQUEST_FOR_PICKUP\nhalf second\ncolour 19 RED\ncolour 1 BLUE\n",
      "g.gcs");
  for (int version : {7, 18}) {
    auto s = parsed;
    gcsim::resolvePenalties(s, version);
    auto g = play(s, 0);
    auto info = gc::parseGamePacket(version, g.encode(version), 19, 3);
    ASSERT_TRUE(info.ok()) << version << " " << gc::name(info.rejection());
    EXPECT_EQ(info->state, gc::GameState::Playing);
    EXPECT_EQ(info->ourScore, 2);
    EXPECT_EQ(info->opponentScore, 1);
    EXPECT_EQ(info->kickoff, gc::Kickoff::Them);
    EXPECT_FALSE(info->firstHalf);
    EXPECT_EQ(info->ourColour, gc::TeamColour::Red);
    EXPECT_TRUE(info->penalised);
    // The name means a different code in each version (v7: 8, v18: 7).
    EXPECT_EQ(gc::penaltyName(version, info->penalty), "REQUEST_FOR_PICKUP");
  }
  auto g = play(parsed, 0);
  // v18 packets are numbered.
  const auto a = gc::v18::decode(g.encode(18));
  const auto b = gc::v18::decode(g.encode(18));
  EXPECT_EQ(static_cast<std::uint8_t>(a->packetNumber + 1), b->packetNumber);
}

TEST(GameModel, V7ReturnPacketsPenaliseAndUnpenalise) {
  gcsim::GameModel g;
  const auto alive = gc::v7::encodeReturn({19, 2, gc::v7::kAlive});
  g.applyReturn(alive, 7);
  auto desc = g.applyReturn(gc::v7::encodeReturn({19, 2, gc::v7::kManualPenalise}), 7);
  ASSERT_TRUE(desc.has_value());
  EXPECT_NE(desc->find("MANUAL_PENALISE"), std::string::npos);
  EXPECT_EQ(g.team(19)->players[1].penalty, gc::v7::kPenaltyManual);
  g.applyReturn(gc::v7::encodeReturn({19, 2, gc::v7::kManualUnpenalise}), 7);
  EXPECT_EQ(g.team(19)->players[1].penalty, 0);
  // Another team's number, garbage and its own broadcasts change nothing.
  g.applyReturn(gc::v7::encodeReturn({55, 2, gc::v7::kManualPenalise}), 7);
  EXPECT_FALSE(g.applyReturn(g.encode(7), 7).has_value());
  EXPECT_FALSE(g.applyReturn(std::vector<std::uint8_t>{1, 2, 3}, 7).has_value());
  EXPECT_EQ(g.team(19)->players[1].penalty, 0);
  // v18 status packets are described but act on nothing.
  gc::v18::ReturnData st;
  st.playerNum = 2;
  st.teamNum = 19;
  EXPECT_TRUE(g.applyReturn(gc::v18::encodeReturn(st), 18).has_value());
}

// Issue 21: the 2013 GameController (GC2 1.1) acts on a robot's message only when it differs from
// the last one of its slot, which starts at 0 = MAN_PENALISE and stays with the slot when the
// teams swap slots at half time. This model is what runswift is tested against.
TEST(GameModel, V7ActsOnlyOnAChangedMessagePerSlot) {
  gcsim::GameModel g;
  const auto msg = [](std::uint32_t m) { return gc::v7::encodeReturn({19, 2, m}); };
  const auto penalty = [&] { return g.team(19)->players[1].penalty; };
  g.applyReturn(msg(gc::v7::kManualPenalise), 7);
  EXPECT_EQ(penalty(), 0) << "the first press is the slot's initial message: ignored";
  g.applyReturn(msg(gc::v7::kManualUnpenalise), 7);
  g.applyReturn(msg(gc::v7::kManualPenalise), 7);
  EXPECT_EQ(penalty(), gc::v7::kPenaltyManual);
  g.applyReturn(msg(gc::v7::kManualUnpenalise), 7);
  EXPECT_EQ(penalty(), 0);
  g.applyReturn(msg(gc::v7::kManualPenalise), 7);
  g.team(19)->players[1] = gcsim::PlayerModel{};  // the referee unpenalises at the GameController
  g.applyReturn(msg(gc::v7::kManualPenalise), 7);
  EXPECT_EQ(penalty(), 0) << "a penalise after a penalise is not a change";
  g.applyReturn(msg(gc::v7::kAlive), 7);
  g.applyReturn(msg(gc::v7::kManualPenalise), 7);
  EXPECT_EQ(penalty(), gc::v7::kPenaltyManual) << "with ALIVE in between it is";

  // Half time: the slots swap; team 19 now sits in the slot whose last message is 0.
  g.team(19)->players[1] = gcsim::PlayerModel{};
  ASSERT_EQ(g.teams[0].number, 19);
  g.swapSlots();
  ASSERT_EQ(g.teams[1].number, 19);
  g.applyReturn(msg(gc::v7::kManualPenalise), 7);
  EXPECT_EQ(penalty(), 0) << "the first press of the second half, without ALIVE";

  // Online: a return packet within the last 2 s.
  EXPECT_TRUE(g.online(19, 2));
  EXPECT_FALSE(g.online(19, 3));
  g.advance(2.5);
  EXPECT_FALSE(g.online(19, 2));
}

// The teams change ends at half time, and the goal colours the packet gives them with them (a
// fixed colour left one team of each half localised at the mirrored spot of the field).
TEST(GameModel, TheGoalColoursChangeWithTheEndsAtHalfTime) {
  gcsim::GameModel g;
  const auto goalOf = [&](gc::TeamColour c) {
    const auto d = gc::v7::decode(g.encode(7));
    EXPECT_TRUE(d.ok());
    const std::uint8_t want = c == gc::TeamColour::Blue ? gc::v7::kTeamBlue : gc::v7::kTeamRed;
    for (const auto& t : d->teams)
      if (t.teamColour == want) return t.goalColour;
    ADD_FAILURE() << "no team of that colour";
    return std::uint8_t{255};
  };
  EXPECT_EQ(goalOf(gc::TeamColour::Blue), gc::v7::kGoalBlue);
  EXPECT_EQ(goalOf(gc::TeamColour::Red), gc::v7::kGoalYellow);
  g.firstHalf = false;
  EXPECT_EQ(goalOf(gc::TeamColour::Blue), gc::v7::kGoalYellow);
  EXPECT_EQ(goalOf(gc::TeamColour::Red), gc::v7::kGoalBlue);
}

TEST(GameModel, BothGoalsYellowAsThe2013Defaults) {
  gcsim::GameModel g;
  g.bothGoalsYellow = true;
  const auto d = gc::v7::decode(g.encode(7));
  ASSERT_TRUE(d.ok());
  EXPECT_EQ(d->teams[0].goalColour, gc::v7::kGoalYellow);
  EXPECT_EQ(d->teams[1].goalColour, gc::v7::kGoalYellow);
}

}  // namespace
