// The real runswift walks (and kicks in) the simulated robot (issue 7 through issue 4's loop): libagent.so hands
// it control, Motion stands up (INITIAL, §6.3.2) and runs FastWalk (§6.8) for the default.*
// walk request, and the robot, by ground truth, goes forward without falling. Only robust facts
// are asserted; the speeds are measured by utils/motion's scenarios.
#include <gtest/gtest.h>

#include <cmath>

#include "SimLoopSupport.hpp"

namespace {

// Runs config/simulator/scenarios/<file> (optionally shortened) with the real runswift; the
// robot's summary, and where its runswift's output is for a failure message.
struct ScenarioRun {
  sim::SimulationSummary summary;
  sim::RobotSummary robot;
  std::string log;
};

ScenarioRun runScenario(const std::string& file, const std::string& tag, double duration = 0) {
  sim::Scenario sc = simloop::scenario(file);
  if (duration > 0) sc.duration = duration;
  const sim::SimulationOptions o = simloop::options(tag);
  sim::Simulation s(simloop::config(), sc, o);
  ScenarioRun r{s.run(), {}, "runswift's output: " + o.runDir + "/robot0/runswift.out"};
  EXPECT_EQ(r.summary.robots.size(), 1u) << file;
  if (!r.summary.robots.empty()) r.robot = r.summary.robots[0];
  return r;
}

}  // namespace

TEST(SimWalk, RealRunswiftWalksForwardWithoutFalling) {
  const ScenarioRun r = runScenario("walk.scn", "walk", 8);
  const sim::RobotSummary& rs = r.robot;
  EXPECT_EQ(rs.status.mode, libagent::AgentMode::Runswift) << r.log;
  EXPECT_FALSE(rs.everFallen) << r.log;
  EXPECT_EQ(rs.status.counters.missedCycles, 0u) << r.log;
  const double forward = rs.end.x - rs.start.x, sideways = rs.end.y - rs.start.y;
  // Standing up takes ~1.5 s; then even a slow walk covers a metre in the remaining 6 s.
  EXPECT_GT(forward, 1000) << "moved " << forward << " mm forward; " << r.log;
  EXPECT_LT(std::abs(sideways), 0.3 * forward) << "drifted " << sideways << " mm sideways";
  EXPECT_LT(std::abs(std::remainder(rs.end.heading - rs.start.heading, 2 * M_PI)), 0.35);
}

// kick.scn: the real runswift's forward kick at full power sends the ball well down the field.
TEST(SimWalk, RealRunswiftKicksTheBallForward) {
  const ScenarioRun r = runScenario("kick.scn", "kick");
  EXPECT_FALSE(r.robot.everFallen) << r.log;
  const sim::SimulationSummary& s = r.summary;
  const double forward = s.ballEnd.x - s.ballStart.x, sideways = s.ballEnd.y - s.ballStart.y;
  // The in-process rig measures 2.2 m +- 0.17 (utils/motion/README.md); a metre is a wide margin.
  EXPECT_GT(forward, 1000) << "ball moved " << forward << " mm forward; " << r.log;
  EXPECT_LT(std::abs(sideways), 0.3 * forward) << "ball went " << sideways << " mm sideways";
}

// walk-turn.scn: the real runswift turns on the spot (the rig measures 92-93 deg/s).
TEST(SimWalk, RealRunswiftTurnsOnTheSpot) {
  const ScenarioRun r = runScenario("walk-turn.scn", "turn", 8);
  const sim::RobotSummary& rs = r.robot;
  EXPECT_FALSE(rs.everFallen) << r.log;
  EXPECT_GT(rs.secondHalfTurned, M_PI / 2) << "turned " << rs.secondHalfTurned << " rad in the last 4 s; " << r.log;
  EXPECT_LT(rs.secondHalfMoved, 300) << "wandered " << rs.secondHalfMoved << " mm while turning on the spot";
}

// getup.scn: two robots with the real runswift pushed onto the front and the back at 4 s; the fall
// guard (§7.4) starts the get-ups (§6.11) and both stand again by the end (the back one rolls
// onto its front first, config/pos/getupBack.pos).
TEST(SimWalk, RealRunswiftGetsUpFromTheFrontAndTheBack) {
  const sim::Scenario sc = simloop::scenario("getup.scn");
  const sim::SimulationOptions o = simloop::options("getup");
  sim::Simulation s(simloop::config(), sc, o);
  const sim::SimulationSummary r = s.run();
  ASSERT_EQ(r.robots.size(), 2u);
  for (int i = 0; i < 2; ++i) {
    const sim::RobotSummary& rs = r.robots[static_cast<std::size_t>(i)];
    const std::string log = "runswift's output: " + o.runDir + "/robot" + std::to_string(i) + "/runswift.out";
    EXPECT_TRUE(rs.everFallen) << "robot" << i << " was not pushed over; " << log;
    EXPECT_FALSE(rs.fallen) << "robot" << i << " is still down at the end; " << log;
    EXPECT_GT(rs.finalTorsoHeight, 0.25) << "robot" << i << "; " << log;
  }
}
