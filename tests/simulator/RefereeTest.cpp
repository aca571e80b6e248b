// The simulator's referee (issue 15) on constructed ground truth: the game's states and halves,
// a goal (score, READY, the other team's kick-off, in the GameController's packet too), the ball
// out over a side line, a robot leaving the field (penalised, lifted, put back), a fallen robot,
// an illegal defender, and manual placement at SET.
#include <gtest/gtest.h>

#include "Referee.hpp"
#include "gamecontroller/GameControlV7.hpp"

namespace {

using sim::Team;

constexpr double kDt = 0.01;

struct Rig {
  sim::MatchRules rules;
  sim::FieldGeometry field;
  std::vector<sim::RobotTruthView> robots;
  sim::BallTruthView ball;
  std::unique_ptr<sim::Referee> ref;
  double t = 0;
  sim::RefereeActions last;

  Rig() {
    rules.halfS = 20;
    rules.initialS = 1;
    rules.readyS = 2;
    rules.setS = 1;
    rules.halftimeS = 1;
    rules.penaltyS = 5;
    rules.fallenS = 3;
    // Red 1 (goalie), red 2, blue 1 (goalie), blue 2; the blue team attacks +x in the first half.
    robots = {{Team::Red, 1, 2700, 0, M_PI, false}, {Team::Red, 2, 1200, 500, M_PI, false},
              {Team::Blue, 1, -2700, 0, 0, false}, {Team::Blue, 2, -300, 0, 0, false}};
    ref = std::make_unique<sim::Referee>(rules, field, robots);
  }
  // Steps until `until` seconds, collecting the actions (applied to the views as the world would).
  sim::RefereeActions runUntil(double until) {
    sim::RefereeActions all;
    for (; t < until - 1e-9; t += kDt) {
      last = ref->step(t, ball, robots);
      if (last.placeBall) {
        ball = {last.placeBall->first, last.placeBall->second, 28};
        all.placeBall = last.placeBall;
      }
      for (int r : last.lift) all.lift.push_back(r);
      for (const auto& p : last.place) {
        robots[static_cast<std::size_t>(p.robot)].x = p.x;
        robots[static_cast<std::size_t>(p.robot)].y = p.y;
        all.place.push_back(p);
      }
    }
    return all;
  }
  gc::GameState state() const { return ref->game().state; }
  gc::v7::ControlData packet() { return *gc::v7::decode(ref->game().encode(7)); }
  std::size_t count(const std::string& kind) const {
    std::size_t n = 0;
    for (const auto& e : ref->events()) n += e.kind == kind;
    return n;
  }
};

TEST(Referee, StatesThroughBothHalves) {
  Rig r;
  EXPECT_EQ(r.state(), gc::GameState::Initial);
  r.runUntil(1.5);
  EXPECT_EQ(r.state(), gc::GameState::Ready);
  r.runUntil(3.5);
  EXPECT_EQ(r.state(), gc::GameState::Set);
  r.runUntil(4.5);
  EXPECT_EQ(r.state(), gc::GameState::Playing);
  EXPECT_EQ(r.packet().kickOffTeam, gc::v7::kTeamBlue);  // the blue team kicks off first
  EXPECT_EQ(r.packet().teams[0].teamNumber, 20);
  r.runUntil(24.5);  // 20 s of PLAYING
  EXPECT_EQ(r.state(), gc::GameState::Finished);
  EXPECT_TRUE(r.packet().firstHalf);
  EXPECT_FALSE(r.ref->finished());
  r.runUntil(26);
  // The second half: INITIAL again, sides changed, slots swapped, red kicks off.
  EXPECT_FALSE(r.packet().firstHalf);
  EXPECT_EQ(r.packet().teams[0].teamNumber, 19);
  EXPECT_EQ(r.ref->attackSign(Team::Blue), -1);
  r.runUntil(30);
  EXPECT_EQ(r.state(), gc::GameState::Playing);
  EXPECT_EQ(r.packet().kickOffTeam, gc::v7::kTeamRed);
  r.runUntil(51);
  EXPECT_TRUE(r.ref->finished());
  EXPECT_NEAR(r.ref->tally().playingS, 40, 0.1);
}

TEST(Referee, GoalScoresAndTheOtherTeamKicksOff) {
  Rig r;
  r.runUntil(5);
  ASSERT_EQ(r.state(), gc::GameState::Playing);
  // Blue 2 dribbles the ball into the +x (yellow) goal that the blue team attacks.
  r.robots[3].x = 2900;
  r.robots[3].y = 100;
  r.ball = {2990, 100, 28};
  r.runUntil(5.05);
  EXPECT_EQ(r.count("goal"), 0u) << "on the line is not over it";
  r.ball = {3060, 100, 28};
  r.runUntil(5.1);
  EXPECT_EQ(r.count("goal"), 1u);
  EXPECT_EQ(r.ref->tally().score[1], 1);  // blue
  EXPECT_EQ(r.ref->tally().score[0], 0);
  EXPECT_EQ(r.state(), gc::GameState::Ready);
  const auto p = r.packet();
  EXPECT_EQ(p.kickOffTeam, gc::v7::kTeamRed);
  EXPECT_EQ(p.teams[0].teamNumber, 20);
  EXPECT_EQ(p.teams[0].score, 1);
  EXPECT_EQ(r.ball.x, 0);  // back on the centre spot
  EXPECT_EQ(r.ref->events().back().kind, "state");
  // Beside the post is no goal.
  r.runUntil(9);
  ASSERT_EQ(r.state(), gc::GameState::Playing);
  r.ball = {-3060, 800, 28};
  r.runUntil(9.1);
  EXPECT_EQ(r.count("goal"), 1u);
  EXPECT_EQ(r.count("ball_out"), 1u);
}

TEST(Referee, BallOverTheSideLineGoesBackTowardsTheKickersGoal) {
  Rig r;
  r.runUntil(5);
  // Red 2 (defends +x) touches the ball last, then it rolls out over the side line.
  r.robots[1].x = 500;
  r.robots[1].y = 1800;
  r.ball = {600, 1900, 28};
  r.runUntil(5.05);
  r.robots[1].x = 500;
  r.robots[1].y = 1000;
  r.ball = {700, 2080, 28};
  const auto a = r.runUntil(5.1);
  ASSERT_TRUE(a.placeBall.has_value());
  EXPECT_NEAR(a.placeBall->first, 700 + 1000, 1);  // 1 m towards red's own goal (+x)
  EXPECT_NEAR(a.placeBall->second, 2025 - 200, 1);
  EXPECT_EQ(r.count("ball_out"), 1u);
  EXPECT_EQ(r.packet().dropInTeam, gc::v7::kTeamRed);
  EXPECT_LT(r.packet().dropInTime, 2);
}

TEST(Referee, LeavingTheFieldIsPenalisedLiftedAndPutBack) {
  Rig r;
  r.runUntil(5);
  r.robots[3].x = 0;
  r.robots[3].y = -2300;  // past the side line by more than 150 mm
  auto a = r.runUntil(5.1);
  ASSERT_EQ(a.lift.size(), 1u);
  EXPECT_EQ(a.lift[0], 3);
  EXPECT_TRUE(r.ref->penalised(3));
  EXPECT_EQ(r.packet().teams[0].players[1].penalty, 6);  // LEAVING_THE_FIELD, v7
  EXPECT_GT(r.packet().teams[0].players[1].secsTillUnpenalised, 0);
  r.robots[3].y = 3000;  // held beside the field while penalised: not judged again
  a = r.runUntil(10.2);
  EXPECT_FALSE(r.ref->penalised(3));
  ASSERT_EQ(a.place.size(), 1u);
  EXPECT_EQ(a.place[0].robot, 3);
  EXPECT_LT(a.place[0].x, 0);  // in blue's own half
  EXPECT_NEAR(std::fabs(a.place[0].y), 2025 - 100, 1);
  EXPECT_EQ(r.packet().teams[0].players[1].penalty, 0);
  EXPECT_EQ(r.ref->tally().penalties[3], 1);
}

TEST(Referee, FallenTooLongAndIllegalDefender) {
  Rig r;
  r.runUntil(5);
  r.robots[1].fallen = true;
  r.runUntil(7);
  EXPECT_FALSE(r.ref->penalised(1)) << "a robot gets 3 s to stand up here";
  EXPECT_EQ(r.ref->tally().falls[1], 1);
  r.runUntil(8.2);
  EXPECT_TRUE(r.ref->penalised(1));
  EXPECT_EQ(r.packet().teams[1].players[1].penalty, 8);  // REQUEST_FOR_PICKUP
  // Red 2 back up; blue 2 (a field player) steps into its own goal box; blue's goalie may.
  r.robots[3].x = -2800;
  r.robots[3].y = 0;
  r.robots[2].x = -2800;
  r.robots[2].y = 300;
  r.runUntil(8.3);
  EXPECT_TRUE(r.ref->penalised(3));
  EXPECT_FALSE(r.ref->penalised(2));
  EXPECT_EQ(r.packet().teams[0].players[1].penalty, 5);  // ILLEGAL_DEFENDER
}

TEST(Referee, SetPlacesRobotsInIllegalPositions) {
  Rig r;
  r.runUntil(1.5);  // READY
  r.robots[1].x = -1000;  // red 2 in blue's half
  r.robots[3].x = -100;   // blue 2: the one kicking-off robot may stand in the centre circle
  const auto a = r.runUntil(3.5);  // SET
  ASSERT_EQ(a.place.size(), 1u);
  EXPECT_EQ(a.place[0].robot, 1);
  EXPECT_GT(a.place[0].x, 0);
  EXPECT_EQ(r.count("placed"), 1u);
}

TEST(Referee, BadRulesAreRefused) {
  sim::MatchRules rules;
  rules.gcVersion = 9;
  EXPECT_THROW(sim::Referee(rules, sim::FieldGeometry{}, {}), std::invalid_argument);
  rules = {};
  rules.halfS = 0;
  EXPECT_THROW(sim::Referee(rules, sim::FieldGeometry{}, {}), std::invalid_argument);
  rules = {};
  rules.blueTeam = rules.redTeam;
  EXPECT_THROW(sim::Referee(rules, sim::FieldGeometry{}, {}), std::invalid_argument);
}

}  // namespace
