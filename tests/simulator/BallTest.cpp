// The ball rolls and stops in a plausible distance, and the ground truth records it.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>

#include "SimTestWorld.hpp"

TEST(Ball, AKickedBallRollsAndStops) {
  sim::SimWorld w(simtest::config(), {simtest::standingAt(-2500, 1500, 0)});
  w.placeBall(-2000, 0, 2000, 0);  // 2 m/s along +x
  double lastX = -2000;
  int still = 0;
  for (int c = 0; c < 2000 && still < 50; ++c) {
    w.step10ms();
    const sim::ObjectTruth b = w.groundTruth().at("ball");  // a copy: the frame is a temporary
    EXPECT_NEAR(b.z, 28, 2);  // rolling, not bouncing
    EXPECT_NEAR(b.y, 0, 50);  // straight
    still = std::hypot(b.vx, b.vy) < 5 ? still + 1 : 0;
    lastX = b.x;
  }
  EXPECT_GE(still, 50) << "the ball never stopped";
  // A 2 m/s kick on felt carpet rolls some metres: 3 to 7 m.
  EXPECT_GT(lastX - -2000, 3000);
  EXPECT_LT(lastX - -2000, 7000);
}

TEST(Ball, GroundTruthIsWrittenEveryCycle) {
  const std::string path = "/tmp/sim_ball_truth_" + std::to_string(getpid()) + ".csv";
  {
    sim::SimWorld w(simtest::config(), {simtest::standingAt(-500, 0, 0)});
    w.placeBall(1000, 500, 0, -1000);
    w.recordGroundTruth(path);
    for (int c = 0; c < 50; ++c) w.step10ms();
  }
  const auto frames = sim::readGroundTruth(path);
  std::remove(path.c_str());
  ASSERT_EQ(frames.size(), 51u);  // the start plus 50 cycles
  EXPECT_EQ(frames[0].timeUs, 0);
  EXPECT_EQ(frames[50].timeUs, 500000);
  const sim::ObjectTruth* robot = frames[50].find("robot0");
  const sim::ObjectTruth* ball = frames[50].find("ball");
  ASSERT_NE(robot, nullptr);
  ASSERT_NE(ball, nullptr);
  EXPECT_NEAR(robot->x, -500, 30);  // between the soles, where it was placed
  EXPECT_NEAR(robot->y, 0, 10);
  EXPECT_FALSE(robot->fallen);
  EXPECT_NEAR(ball->x, 1000, 10);
  EXPECT_LT(ball->y, 500 - 350);  // rolled about 0.45 m towards -y in 0.5 s
  EXPECT_LT(ball->vy, -500);
}

// Issue 20: the divergence error gave the time after MuJoCo's reset (t = 0) and, printed by the
// simulator, read "simulator: simulator: ...". A ball thrown at an absurd speed diverges.
TEST(Physics, ADivergenceSaysWhenItHappenedWithoutAPrefix) {
  sim::SimWorld w(simtest::config(), {simtest::standingAt(-2500, 1500, 0)});
  for (int c = 0; c < 50; ++c) w.step10ms();
  w.placeBall(-2000, 0, 1e30, 1e30);
  std::string what = "(no divergence)";
  try {
    for (int c = 0; c < 100; ++c) w.step10ms();
  } catch (const std::runtime_error& e) {
    what = e.what();
  }
  ASSERT_EQ(what.rfind("the physics diverged at t = ", 0), 0u) << what;
  const double t = std::stod(what.substr(std::string("the physics diverged at t = ").size()));
  EXPECT_GT(t, 0.49) << what << ": the step's own time, not the reset state's";
  EXPECT_LT(t, 1.6) << what;
}
