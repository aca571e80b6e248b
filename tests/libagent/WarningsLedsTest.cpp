// Warnings once per crossing (hysteresis), spoken joint names, and the LED overlays (§3.1.1).
#include <gtest/gtest.h>

#include <cmath>

#include "core/LedDisplay.hpp"
#include "core/Warnings.hpp"

using namespace libagent;

TEST(Hysteresis, FiresOncePerCrossingDespiteNoise) {
  Hysteresis h(70.0f, 5.0f, true);
  int fired = 0;
  for (int i = 0; i < 1000; ++i) {
    const float noise = 1.5f * std::sin(static_cast<float>(i) * 1.7f);
    fired += h.update(69.5f + noise);  // chatters around 70
  }
  EXPECT_EQ(fired, 1);
  EXPECT_FALSE(h.update(66.0f));  // not cool enough to re-arm ...
  EXPECT_FALSE(h.update(71.0f));
  EXPECT_FALSE(h.update(64.9f));  // ... now it is
  EXPECT_TRUE(h.update(70.5f));
  EXPECT_FALSE(h.update(std::nanf("")));
}

TEST(Hysteresis, BelowDirectionForTheBattery) {
  Hysteresis h(0.2f, 0.05f, false);
  EXPECT_FALSE(h.update(0.5f));
  EXPECT_TRUE(h.update(0.19f));
  EXPECT_FALSE(h.update(0.21f));
  EXPECT_FALSE(h.update(0.15f));
  EXPECT_FALSE(h.update(0.26f));
  EXPECT_TRUE(h.update(0.1f));
}

TEST(SpokenJointName, ReadableForFlite) {
  EXPECT_EQ(spokenJointName(body::Joints::LKneePitch), "left knee pitch");
  EXPECT_EQ(spokenJointName(body::Joints::RShoulderRoll), "right shoulder roll");
  EXPECT_EQ(spokenJointName(body::Joints::HeadYaw), "head yaw");
  EXPECT_EQ(spokenJointName(body::Joints::LHipYawPitch), "left hip yaw pitch");
}

TEST(LedDisplay, EarsShowOneSegmentPerTenPercent) {
  EXPECT_EQ(batterySegments(1.0f), 10);
  EXPECT_EQ(batterySegments(0.0f), 0);
  EXPECT_EQ(batterySegments(0.42f), 4);
  EXPECT_EQ(batterySegments(0.46f), 5);
  EXPECT_EQ(batterySegments(1.7f), 10);
  EXPECT_EQ(batterySegments(std::nanf("")), 0);
  LedArray leds{};
  showBattery(0.3f, leds);
  for (std::size_t i = 0; i < body::LEDs::EAR_SEGMENTS; ++i) {
    EXPECT_EQ(leds[body::LEDs::LeftEar0 + i], i < 3 ? 1.0f : 0.0f);
    EXPECT_EQ(leds[body::LEDs::RightEar0 + i], i < 3 ? 1.0f : 0.0f);
  }
}

TEST(LedDisplay, ChestShowsWhoControlsMotion) {
  using body::LEDs::ChestBlue;
  using body::LEDs::ChestGreen;
  using body::LEDs::ChestRed;
  LedArray leds{};
  leds[ChestBlue] = 1.0f;  // runswift's colour
  showMode(AgentMode::Runswift, 0, leds);
  EXPECT_EQ(leds[ChestBlue], 1.0f);
  showMode(AgentMode::NoContact, 0, leds);
  EXPECT_EQ(leds[ChestRed], 1.0f);
  EXPECT_EQ(leds[ChestBlue], 0.0f);
  int greenOn = 0, greenOff = 0;
  for (std::uint64_t c = 0; c < 200; ++c) {
    showMode(AgentMode::Limp, c, leds);
    (leds[ChestGreen] == 1.0f ? greenOn : greenOff)++;
    EXPECT_EQ(leds[ChestRed], 0.0f);
  }
  EXPECT_EQ(greenOn, 100);  // blinks at 1 Hz
  EXPECT_EQ(greenOff, 100);
}

TEST(LedDisplay, HeadLimpLightsTheTopEyeSegmentsOnly) {
  LedArray leds{};
  showHeadLimp(leds);
  float sum = 0;
  for (float v : leds) sum += v;
  EXPECT_EQ(sum, 2.0f);
  EXPECT_EQ(leds[body::LEDs::LeftEyeRed0], 1.0f);
  EXPECT_EQ(leds[body::LEDs::RightEyeRed0], 1.0f);
}

TEST(LedDisplay, RunswiftsLedCommandBecomesIntensities) {
  ActionCommand::LED c;
  c.leftEar = 0x005;
  c.rightEar = 0x200;
  c.leftEye = {true, false, true};
  c.chestButton = {false, true, false};
  LedArray leds{};
  fromCommand(c, leds);
  EXPECT_EQ(leds[body::LEDs::LeftEar0 + 0], 1.0f);
  EXPECT_EQ(leds[body::LEDs::LeftEar0 + 1], 0.0f);
  EXPECT_EQ(leds[body::LEDs::LeftEar0 + 2], 1.0f);
  EXPECT_EQ(leds[body::LEDs::RightEar0 + 9], 1.0f);
  for (std::size_t i = 0; i < body::LEDs::EYE_SEGMENTS; ++i) {
    EXPECT_EQ(leds[body::LEDs::LeftEyeRed0 + i], 1.0f);
    EXPECT_EQ(leds[body::LEDs::LeftEyeRed0 + body::LEDs::EYE_SEGMENTS + i], 0.0f);
    EXPECT_EQ(leds[body::LEDs::LeftEyeRed0 + 2 * body::LEDs::EYE_SEGMENTS + i], 1.0f);
  }
  EXPECT_EQ(leds[body::LEDs::ChestGreen], 1.0f);
}
