// The real runswift walks (and kicks in) the simulated robot (issue 7 through issue 4's loop): libagent.so hands
// it control, Motion stands up (INITIAL, §6.3.2) and runs FastWalk (§6.8) for the default.*
// walk request, and the robot, by ground truth, goes forward without falling. Only robust facts
// are asserted; the speeds are measured by utils/motion's scenarios.
#include <gtest/gtest.h>

#include <cmath>

#include "SimLoopSupport.hpp"

TEST(SimWalk, RealRunswiftWalksForwardWithoutFalling) {
  sim::Scenario sc = simloop::scenario("walk.scn");
  sc.duration = 8;
  const sim::SimulationOptions o = simloop::options("walk");
  sim::Simulation s(simloop::config(), sc, o);
  const sim::SimulationSummary r = s.run();
  ASSERT_EQ(r.robots.size(), 1u);
  const sim::RobotSummary& rs = r.robots[0];
  const std::string log = "runswift's output: " + o.runDir + "/robot0/runswift.out";
  EXPECT_EQ(rs.status.mode, libagent::AgentMode::Runswift) << log;
  EXPECT_FALSE(rs.everFallen) << log;
  EXPECT_EQ(rs.status.counters.missedCycles, 0u) << log;
  const double forward = rs.end.x - rs.start.x, sideways = rs.end.y - rs.start.y;
  // Standing up takes ~1.5 s; then even a slow walk covers a metre in the remaining 6 s.
  EXPECT_GT(forward, 1000) << "moved " << forward << " mm forward; " << log;
  EXPECT_LT(std::abs(sideways), 0.3 * forward) << "drifted " << sideways << " mm sideways";
  EXPECT_LT(std::abs(std::remainder(rs.end.heading - rs.start.heading, 2 * M_PI)), 0.35);
}

// kick.scn: the real runswift's forward kick at full power sends the ball well down the field.
TEST(SimWalk, RealRunswiftKicksTheBallForward) {
  sim::Scenario sc = simloop::scenario("kick.scn");
  const sim::SimulationOptions o = simloop::options("kick");
  sim::Simulation s(simloop::config(), sc, o);
  const sim::SimulationSummary r = s.run();
  ASSERT_EQ(r.robots.size(), 1u);
  const sim::RobotSummary& rs = r.robots[0];
  const std::string log = "runswift's output: " + o.runDir + "/robot0/runswift.out";
  EXPECT_FALSE(rs.everFallen) << log;
  const double forward = r.ballEnd.x - r.ballStart.x, sideways = r.ballEnd.y - r.ballStart.y;
  // The in-process rig measures 2.2 m +- 0.17 (utils/motion/README.md); a metre is a wide margin.
  EXPECT_GT(forward, 1000) << "ball moved " << forward << " mm forward; " << log;
  EXPECT_LT(std::abs(sideways), 0.3 * forward) << "ball went " << sideways << " mm sideways";
}

// walk-turn.scn: the real runswift turns on the spot (the rig measures 92-93 deg/s).
TEST(SimWalk, RealRunswiftTurnsOnTheSpot) {
  sim::Scenario sc = simloop::scenario("walk-turn.scn");
  sc.duration = 8;
  const sim::SimulationOptions o = simloop::options("turn");
  sim::Simulation s(simloop::config(), sc, o);
  const sim::SimulationSummary r = s.run();
  ASSERT_EQ(r.robots.size(), 1u);
  const sim::RobotSummary& rs = r.robots[0];
  const std::string log = "runswift's output: " + o.runDir + "/robot0/runswift.out";
  EXPECT_FALSE(rs.everFallen) << log;
  EXPECT_GT(rs.secondHalfTurned, M_PI / 2) << "turned " << rs.secondHalfTurned << " rad in the last 4 s; " << log;
  EXPECT_LT(rs.secondHalfMoved, 300) << "wandered " << rs.secondHalfMoved << " mm while turning on the spot";
}
