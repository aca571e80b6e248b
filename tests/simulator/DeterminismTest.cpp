// The same world run twice gives the same trajectory: the property the later lockstep clock
// builds on (issue 4: "lockstep runs from the same scenario and seed give the same trajectory").
#include <gtest/gtest.h>

#include "SimTestWorld.hpp"

namespace {

std::vector<sim::GroundTruthFrame> run() {
  sim::SimWorld w(simtest::config(), sim::kickOffSetups(2));
  w.placeBall(0, 0, 800, 300);
  std::vector<sim::GroundTruthFrame> out;
  for (int c = 0; c < 300; ++c) {
    if (c == 50) w.push(1, {0, 3.5, 0});
    for (int r = 0; r < 2; ++r) w.command(r, sim::standPose(1.0f));
    w.step10ms();
    out.push_back(w.groundTruth());
  }
  return out;
}

}  // namespace

TEST(Determinism, RepeatedRunsGiveTheSameTrajectory) {
  const auto a = run(), b = run();
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i)
    for (std::size_t k = 0; k < a[i].objects.size(); ++k) {
      EXPECT_EQ(a[i].objects[k].x, b[i].objects[k].x) << i << " " << k;
      EXPECT_EQ(a[i].objects[k].y, b[i].objects[k].y) << i << " " << k;
      EXPECT_EQ(a[i].objects[k].heading, b[i].objects[k].heading) << i << " " << k;
    }
  EXPECT_TRUE(a.back().objects[1].fallen);  // the push did something worth repeating
}
