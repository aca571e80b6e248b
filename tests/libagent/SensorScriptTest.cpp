// The DCM host's sensor scripts: steps, ramps, and errors that name the file and line.
#include <gtest/gtest.h>

#include <sstream>

#include "SensorScript.hpp"

using dcmhost::SensorScript;

TEST(SensorScript, StepsAndRamps) {
  std::istringstream in(
      "# a comment\n"
      "5 ChestBoardButton 1\n"
      "8 ChestBoardButton 0   # released\n"
      "0 temperature.LKneePitch 40\n"
      "10 temperature.LKneePitch 80 ramp 4\n"
      "2 sonar.Right3 0.5\n");
  SensorScript s = SensorScript::parse(in, "t.txt");
  EXPECT_EQ(s.size(), 5u);
  EXPECT_EQ(s.lastCycle(), 14u);
  SensorValues v{};
  std::vector<float> button, temp;
  for (std::uint64_t c = 0; c <= 15; ++c) {
    s.apply(c, v);
    button.push_back(v.sensors[body::Sensors::ChestBoardButton]);
    temp.push_back(v.jointTemperatures[body::Joints::LKneePitch]);
  }
  EXPECT_EQ(button[4], 0.0f);
  EXPECT_EQ(button[5], 1.0f);
  EXPECT_EQ(button[7], 1.0f);
  EXPECT_EQ(button[8], 0.0f);
  EXPECT_EQ(temp[9], 40.0f);
  EXPECT_EQ(temp[10], 40.0f);
  EXPECT_EQ(temp[12], 60.0f);
  EXPECT_EQ(temp[14], 80.0f);
  EXPECT_EQ(temp[15], 80.0f);
  EXPECT_EQ(v.sonar[body::Sonar::index(body::Sonar::Right, 3)], 0.5f);
}

TEST(SensorScript, BadLinesNameFileAndLine) {
  const std::pair<const char*, const char*> cases[] = {
      {"1 ChestBoardButton\n", "t.txt:1: expected"},
      {"\n\nx ChestBoardButton 1\n", "t.txt:3: bad cycle 'x'"},
      {"1 NoSuchSensor 1\n", "t.txt:1: unknown key 'NoSuchSensor'"},
      {"1 angle.LKnee 1\n", "unknown key 'angle.LKnee'"},
      {"1 sonar.Left10 1\n", "unknown key"},
      {"1 BatteryCharge abc\n", "bad value 'abc'"},
      {"1 BatteryCharge nan\n", "bad value 'nan'"},
      {"1 BatteryCharge 1 slope 3\n", "expected 'ramp'"},
      {"1 BatteryCharge 1 ramp 0\n", "at least 1 cycle"},
      {"-1 BatteryCharge 1\n", "whole number"},
      {"1.5 BatteryCharge 1\n", "whole number"},
  };
  for (const auto& [text, expected] : cases) {
    std::istringstream in(text);
    try {
      SensorScript::parse(in, "t.txt");
      ADD_FAILURE() << "accepted: " << text;
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find(expected), std::string::npos) << e.what();
    }
  }
  EXPECT_THROW(SensorScript::load("/nonexistent/script.txt"), std::runtime_error);
}
