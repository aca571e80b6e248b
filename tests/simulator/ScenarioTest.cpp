// Scenario files: what they say, and errors that name the file and line.
#include <gtest/gtest.h>

#include <filesystem>

#include "Scenario.hpp"
#include "Match.hpp"
#include "SimLoopSupport.hpp"
#include "../support/ErrorText.hpp"

namespace {

std::string errorOf(const std::string& text) {
  return testsupport::errorText<sim::ScenarioError>([&] { sim::parseScenario(text, "x.scn"); });
}

TEST(Scenario, ParsesEverySection) {
  const sim::Scenario s = sim::parseScenario(R"(# a comment
[scenario]
duration = 4.5   # s
clock = realtime
cameras = on
seed = 7
red_team = 3
blue_team = 4
[robot]
team = blue
player = 3
pose = 100 -200 90
runswift = attach
[robot]
runswift = none
args = --default.body STAND
[ball]
position = 10 20
velocity = -300 0
[events]
2.0 push 1 4 0
1.0 press 0 chest 0.2
3.0 kill 0
3.0 limp 1
)",
                                             "x.scn");
  EXPECT_EQ(s.duration, 4.5);
  EXPECT_EQ(s.clock, sim::ClockMode::RealTime);
  EXPECT_TRUE(s.cameras);
  EXPECT_EQ(s.seed, 7u);
  EXPECT_EQ(s.redTeam, 3);
  EXPECT_EQ(s.blueTeam, 4);
  ASSERT_EQ(s.robots.size(), 2u);
  EXPECT_EQ(s.robots[0].team, sim::Team::Blue);
  EXPECT_EQ(s.robots[0].player, 3);
  EXPECT_EQ(s.robots[0].x, 100);
  EXPECT_EQ(s.robots[0].y, -200);
  EXPECT_EQ(s.robots[0].headingDeg, 90);
  EXPECT_EQ(s.robots[0].runswift, sim::RunswiftMode::Attach);
  EXPECT_EQ(s.robots[1].team, sim::Team::Red);
  EXPECT_EQ(s.robots[1].player, 2);
  EXPECT_EQ(s.robots[1].runswift, sim::RunswiftMode::None);
  EXPECT_EQ(s.robots[1].args, (std::vector<std::string>{"--default.body", "STAND"}));
  EXPECT_EQ(s.ballX, 10);
  EXPECT_EQ(s.ballVx, -300);
  ASSERT_EQ(s.events.size(), 4u);  // sorted by time, file order within a time
  EXPECT_EQ(s.events[0].kind, sim::ScenarioEvent::Kind::Press);
  EXPECT_EQ(s.events[0].button, sim::Button::Chest);
  EXPECT_EQ(s.events[0].seconds, 0.2);
  EXPECT_EQ(s.events[1].kind, sim::ScenarioEvent::Kind::Push);
  EXPECT_EQ(s.events[1].robot, 1);
  EXPECT_EQ(s.events[1].impulse, (sim::Vec3{4, 0, 0}));
  EXPECT_EQ(s.events[2].kind, sim::ScenarioEvent::Kind::Kill);
  EXPECT_EQ(s.events[3].kind, sim::ScenarioEvent::Kind::Limp);
  EXPECT_EQ(s.events[3].line, 24);
}

TEST(Scenario, LiftAndPlaceEvents) {  // a kidnap (issue 13): picked up, carried, put down
  const sim::Scenario s = sim::parseScenario("[robot]\n[events]\n20 lift 0 -2294 398\n22 place 0 -294 398 -25\n", "k.scn");
  ASSERT_EQ(s.events.size(), 2u);
  EXPECT_EQ(s.events[0].kind, sim::ScenarioEvent::Kind::Lift);
  EXPECT_EQ(s.events[0].x, -2294);
  EXPECT_EQ(s.events[0].y, 398);
  EXPECT_EQ(s.events[1].kind, sim::ScenarioEvent::Kind::Place);
  EXPECT_EQ(s.events[1].at, 22);
  EXPECT_EQ(s.events[1].x, -294);
  EXPECT_EQ(s.events[1].headingDeg, -25);
}

TEST(Scenario, BallEvents) {  // a shot at the goalie (issue 14), a ball put back
  const sim::Scenario s = sim::parseScenario("[robot]\n[events]\n8 ball -1200 100 -1500 300\n9 ball 0 0\n", "g.scn");
  ASSERT_EQ(s.events.size(), 2u);
  EXPECT_EQ(s.events[0].kind, sim::ScenarioEvent::Kind::Ball);
  EXPECT_EQ(s.events[0].x, -1200);
  EXPECT_EQ(s.events[0].y, 100);
  EXPECT_EQ(s.events[0].vx, -1500);
  EXPECT_EQ(s.events[0].vy, 300);
  EXPECT_EQ(s.events[1].vx, 0);
  EXPECT_EQ(errorOf("[robot]\n[events]\n1 ball 0 0 5\n"), "x.scn:3: 'ball' takes X Y [VX VY] (mm, mm/s), not 3 value(s)");
  EXPECT_EQ(errorOf("[robot]\n[events]\n1 ball 0 zero\n"), "x.scn:3: bad number 'zero' for the ball's y");
}

// The event in a running simulation: the ball is where the event put it, rolling its way.
TEST(Scenario, ABallEventPutsTheBallThereRolling) {
  sim::Scenario sc = sim::parseScenario("[robot]\nrunswift = none\n[ball]\nposition = 0 0\n"
                                        "[events]\n0.5 ball -1200 100 -1500 300\n", "shot.scn");
  sim::Simulation s(simloop::config(), sc, simloop::options("ballev"));
  s.start();
  while (s.world().timeUs() < 400'000) s.cycle();
  const sim::ObjectTruth before = s.world().ballTruth();
  EXPECT_NEAR(before.x, 0, 1);
  while (s.world().timeUs() < 600'000) s.cycle();
  const sim::ObjectTruth after = s.world().ballTruth();
  // 0.1 s of rolling after the event: ~150 mm further along -x, slowed a little by the carpet.
  EXPECT_LT(after.x, -1250);
  EXPECT_GT(after.x, -1400);
  EXPECT_LT(after.vx, -1000);
  EXPECT_GT(after.vy, 100);
}

TEST(Scenario, ErrorsNameTheFileAndLine) {
  EXPECT_EQ(errorOf("[scenario]\nduraton = 3\n[robot]\n"), "x.scn:2: unknown key 'duraton' in [scenario]");
  EXPECT_EQ(errorOf("[robot]\npose = 1 2\n"), "x.scn:2: pose (x mm, y mm, heading deg) takes 3 numbers, not 2");
  EXPECT_EQ(errorOf("[robot]\nplayer = 5\n"), "x.scn:2: player must be a whole number in 1..4, not '5'");
  EXPECT_EQ(errorOf("[robot]\nteam = green\n"), "x.scn:2: team must be red or blue, not 'green'");
  EXPECT_EQ(errorOf("[scenario]\nduration = -1\n"),
            "x.scn:2: duration must be positive and at most 1000000 (simulated seconds)");
  // Issue 20: 1e300 ran 0 s and exited 0 (the cycle count overflowed).
  EXPECT_EQ(errorOf("[scenario]\nduration = 1e300\n"),
            "x.scn:2: duration must be positive and at most 1000000 (simulated seconds)");
  EXPECT_EQ(errorOf("[scenario]\nduration = 3s\n"), "x.scn:2: bad number '3s' for duration");
  EXPECT_EQ(errorOf("[scenario]\nclock = fast\n"), "x.scn:2: clock must be lockstep or realtime, not 'fast'");
  EXPECT_EQ(errorOf("[robots]\n"), "x.scn:1: unknown section [robots] (scenario, robot, ball, events, match)");
  EXPECT_EQ(errorOf("duration = 3\n"), "x.scn:1: 'duration = 3' before any [section]");
  EXPECT_EQ(errorOf("[robot]\n[events]\n1 jump 0\n"),
            "x.scn:3: unknown event 'jump' (press, push, kill, term, limp, lift, place, ball)");
  EXPECT_EQ(errorOf("[robot]\n[events]\n1 place 0 1 2\n"), "x.scn:3: 'place' takes 3 value(s) after the robot, not 2");
  EXPECT_EQ(errorOf("[robot]\n[events]\n1 press 0 nose 1\n"),
            "x.scn:3: unknown button 'nose' (chest, lfoot_left, lfoot_right, rfoot_left, rfoot_right)");
  EXPECT_EQ(errorOf("[robot]\n[events]\n1 push 0 4\n"), "x.scn:3: 'push' takes 2..3 value(s) after the robot, not 1");
  EXPECT_EQ(errorOf("[robot]\n[events]\n1 kill 1\n"), "x.scn:3: robot 1 does not exist (the scenario has 1)");
  EXPECT_EQ(errorOf("[scenario]\n"), "x.scn: no [robot] section (a scenario needs 1 to 6 robots)");
  EXPECT_EQ(errorOf("[robot]\n[robot]\n"), "x.scn:2: player 2 of this team is already robot 0");
  EXPECT_EQ(errorOf(std::string(7, ' ') + "\n[robot]\n[robot]\nplayer=1\n[robot]\nplayer=3\n[robot]\nplayer=4\n"
                    "[robot]\nteam=blue\n[robot]\nteam=blue\nplayer=1\n[robot]\n"),
            "x.scn:14: at most 6 robots");
  EXPECT_THROW(sim::loadScenario("/nonexistent/x.scn"), sim::ScenarioError);
}

// Issue 20: a scenario, a robot model or any other file the simulator reads is a regular file
// under a size limit (utils/ReadFile.hpp), refused by name otherwise.
TEST(Scenario, OnlyARegularFileOfBoundedSizeIsRead) {
  auto messageOf = [](const std::string& path) {
    try {
      sim::loadScenario(path);
    } catch (const sim::ScenarioError& e) {
      return std::string(e.what());
    }
    return std::string("(loaded)");
  };
  EXPECT_EQ(messageOf("/dev/zero"), "scenario /dev/zero: a character device, not a regular file");
  EXPECT_EQ(messageOf("/"), "scenario /: a directory, not a regular file");
}

TEST(Scenario, EveryShippedScenarioLoads) {
  int n = 0;
  for (const auto& e : std::filesystem::directory_iterator(std::string(SOURCE_DIR) + "/config/simulator/scenarios")) {
    if (e.path().extension() != ".scn") continue;
    EXPECT_NO_THROW(sim::loadScenario(e.path().string())) << e.path();
    ++n;
  }
  EXPECT_GE(n, 3);
}

// Issue 22: the simulator gives its robots loopback addresses; a scenario that sets them must say
// network = real.
TEST(Scenario, NetworkKeysNeedARealNetwork) {
  EXPECT_EQ(errorOf("[robot]\nargs = --transmitter.address 192.168.0.255\n"),
            "x.scn:1: args set transmitter.address, but the simulator gives its robots loopback addresses; "
            "add 'network = real' to [scenario] to choose them yourself");
  EXPECT_EQ(errorOf("[scenario]\nnetwork = real\n[robot]\nargs = --receiver.address 127.0.0.1\n"), "(no error)");
  EXPECT_EQ(errorOf("[scenario]\nnetwork = lan\n"), "x.scn:2: network must be loopback or real, not 'lan'");
}

// Issue 15: a [match] places its own robots and takes no events; its values are checked.
TEST(Scenario, MatchSection) {
  const sim::Scenario sc = sim::parseScenario(
      "[scenario]\nred_team = 5\n[match]\nplayers = 2\nhalf = 60\ngc_version = 18\ngc_port = 4000\n"
      "args = --default.body STAND\nblue_args = --behaviour.skill Stand\n",
      "m.scn");
  ASSERT_TRUE(sc.match.has_value());
  EXPECT_EQ(sc.match->rules.playersPerTeam, 2);
  EXPECT_EQ(sc.match->rules.halfS, 60);
  EXPECT_EQ(sc.match->rules.gcVersion, 18);
  EXPECT_EQ(sc.match->rules.redTeam, 5);
  EXPECT_EQ(sc.match->gcPort, 4000);
  EXPECT_EQ(sc.match->args, (std::vector<std::string>{"--default.body", "STAND"}));
  EXPECT_EQ(sc.match->blueArgs, (std::vector<std::string>{"--behaviour.skill", "Stand"}));
  EXPECT_TRUE(sc.match->redArgs.empty());
  EXPECT_TRUE(sc.robots.empty());
  // The line-up: every robot gets args, then its own team's.
  sim::Scenario lined = sc;
  sim::addMatchLineup(lined, sim::FieldGeometry{});
  ASSERT_EQ(lined.robots.size(), 4u);
  for (const sim::ScenarioRobot& r : lined.robots)
    EXPECT_EQ(r.args.size(), r.team == sim::Team::Blue ? 4u : 2u);
  EXPECT_EQ(errorOf("[match]\n[robot]\n"),
            "x.scn: a [match] places its own robots (both teams' line-up): no [robot] sections");
  EXPECT_EQ(errorOf("[match]\nplayers = 7\n"), "x.scn:2: players must be a whole number in 1..5, not '7'");
  EXPECT_EQ(errorOf("[match]\ngc_version = 9\n"), "x.scn:2: gc_version must be 7 or 18");
  EXPECT_EQ(errorOf("[match]\nreferee = strict\n"), "x.scn:2: unknown key 'referee' in [match]");
}

}  // namespace
