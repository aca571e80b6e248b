#include <gtest/gtest.h>

#include "FootSensors.hpp"

TEST(FootSensors, ForceIsSharedByCentreOfPressure) {
  const sim::FsrLayout l{0.07, -0.03, 0.03, -0.02};
  auto s = sim::shareAmongFsrs(l, 0.02, 0.005, 40);  // the pads' centre
  EXPECT_NEAR(s[0] + s[1] + s[2] + s[3], 40, 1e-9);
  for (double v : s) EXPECT_NEAR(v, 10, 1e-9);
  s = sim::shareAmongFsrs(l, 0.07, 0.03, 8);  // on the front-left pad
  EXPECT_NEAR(s[0], 8, 1e-9);
  EXPECT_NEAR(s[1] + s[2] + s[3], 0, 1e-9);
  s = sim::shareAmongFsrs(l, -0.2, -0.2, 8);  // beyond the rear-right corner: clamped
  EXPECT_NEAR(s[3], 8, 1e-9);
  // The centre of pressure of the shares is the contact point.
  s = sim::shareAmongFsrs(l, 0.045, -0.01, 10);
  const double x = (s[0] + s[1]) * 0.07 + (s[2] + s[3]) * -0.03;
  const double y = (s[0] + s[2]) * 0.03 + (s[1] + s[3]) * -0.02;
  EXPECT_NEAR(x / 10, 0.045, 1e-9);
  EXPECT_NEAR(y / 10, -0.01, 1e-9);
}

TEST(FootSensors, SonarEchoesFollowThe2010Report) {
  // Rays of one object merge; objects come nearest first; closer than 0.3 m reads 0.3.
  auto e = sim::sonarEchoes({1.21, 0.2, 1.2, 1.23, 0.8}, 10, 0.3f, 2.54f);
  ASSERT_EQ(e.size(), 10u);
  EXPECT_FLOAT_EQ(e[0], 0.3f);
  EXPECT_FLOAT_EQ(e[1], 0.8f);
  EXPECT_FLOAT_EQ(e[2], 1.2f);
  EXPECT_FLOAT_EQ(e[3], 2.54f);  // no further echo
  // Nothing within range: every echo reads the maximum.
  e = sim::sonarEchoes({3.0, 7.5}, 10, 0.3f, 2.54f);
  for (float v : e) EXPECT_FLOAT_EQ(v, 2.54f);
  // At most `echoes` of them.
  e = sim::sonarEchoes({0.5, 0.7, 0.9, 1.1}, 2, 0.3f, 2.54f);
  ASSERT_EQ(e.size(), 2u);
  EXPECT_FLOAT_EQ(e[1], 0.7f);
}
