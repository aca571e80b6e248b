// The simulated camera's controls (SimCameraControls.hpp, issue 18): the neutral settings leave
// the render alone; exposure and gain scale Y and burn it out, contrast, brightness, saturation
// and the balances do what the model says; unmodelled controls and values out of range are
// refused saying why.
#include <gtest/gtest.h>
#include <linux/videodev2.h>

#include <vector>

#include "perception/vision/camera/SimCameraControls.hpp"

using vision::SimCameraControls;

namespace {
std::vector<std::uint8_t> pixels(std::uint8_t y, std::uint8_t u, std::uint8_t v) { return {y, u, y, v, y, u, y, v}; }
}  // namespace

TEST(SimCameraControls, NeutralSettingsLeaveTheRenderAlone) {
  SimCameraControls c;
  auto p = pixels(100, 90, 170);
  EXPECT_FALSE(c.apply(p.data(), p.size()));
  EXPECT_EQ(p, pixels(100, 90, 170));
  EXPECT_EQ(c.set(V4L2_CID_EXPOSURE, 250), "");  // the neutral value again: still untouched
  EXPECT_FALSE(c.apply(p.data(), p.size()));
}

TEST(SimCameraControls, EachControlChangesThePixelsAsTheModelSays) {
  SimCameraControls c;
  auto p = pixels(100, 90, 170);
  ASSERT_EQ(c.set(V4L2_CID_EXPOSURE, 500), "");  // twice the light
  ASSERT_TRUE(c.apply(p.data(), p.size()));
  EXPECT_EQ(p, pixels(200, 90, 170));
  p = pixels(200, 90, 170);
  c.apply(p.data(), p.size());
  EXPECT_EQ(p[0], 255);  // burnt out
  ASSERT_EQ(c.set(V4L2_CID_GAIN, 32), "");  // and half the gain: the light of the neutral settings
  p = pixels(100, 90, 170);
  EXPECT_FALSE(c.apply(p.data(), p.size()) && p != pixels(100, 90, 170));
  ASSERT_EQ(c.set(V4L2_CID_EXPOSURE, 250), "");
  ASSERT_EQ(c.set(V4L2_CID_GAIN, 64), "");
  ASSERT_EQ(c.set(V4L2_CID_CONTRAST, 32), "");  // half the contrast about 128
  ASSERT_EQ(c.set(V4L2_CID_BRIGHTNESS, 138), "");  // +10
  ASSERT_EQ(c.set(V4L2_CID_SATURATION, 64), "");   // half the chroma about 128
  ASSERT_EQ(c.set(V4L2_CID_RED_BALANCE, 168), "");  // V + 10
  p = pixels(100, 90, 170);
  ASSERT_TRUE(c.apply(p.data(), p.size()));
  EXPECT_EQ(p, pixels(124, 109, 159));  // 128 - 28/2 + 10; 128 - 38/2; 128 + 42/2 + 10
  EXPECT_EQ(c.values().contrast, 32);
}

TEST(SimCameraControls, UnmodelledControlsAndBadValuesAreRefused) {
  SimCameraControls c;
  EXPECT_NE(c.set(V4L2_CID_HUE, 3).find("models exposure, gain"), std::string::npos);
  EXPECT_NE(c.set(V4L2_CID_EXPOSURE, 600).find("exposure is 0..510, not 600"), std::string::npos);
  EXPECT_NE(c.set(V4L2_CID_EXPOSURE_AUTO, V4L2_EXPOSURE_AUTO).find("no automatic exposure"), std::string::npos);
  EXPECT_EQ(c.set(V4L2_CID_EXPOSURE_AUTO, V4L2_EXPOSURE_MANUAL), "");
  EXPECT_EQ(c.set(V4L2_CID_AUTO_WHITE_BALANCE, 0), "");
  EXPECT_EQ(c.values(), SimCameraControls::Values{});
}
