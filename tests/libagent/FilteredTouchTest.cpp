// FilteredTouch (§6.16): 8 of the last 10 sonar readings under 60 cm make an obstacle.
#include <gtest/gtest.h>

#include <vector>

#include "motion/touch/FilteredTouch.hpp"

namespace {
// A Touch that plays back a list of (left, right) first-echo readings, one per frame.
class ScriptedTouch final : public Touch {
 public:
  explicit ScriptedTouch(std::vector<std::pair<float, float>> r) : readings_(std::move(r)) {}
  TouchFrame read() override {
    TouchFrame f;
    const auto& [l, r] = readings_[std::min(next_, readings_.size() - 1)];
    f.sensors.sonar.fill(1.5f);
    f.sensors.sonar[body::Sonar::index(body::Sonar::Left, 0)] = l;
    f.sensors.sonar[body::Sonar::index(body::Sonar::Right, 0)] = r;
    f.sensors.jointAngles[3] = 0.7f;
    f.sequence = ++next_;
    return f;
  }

 private:
  std::vector<std::pair<float, float>> readings_;
  std::size_t next_ = 0;
};

float left(const TouchFrame& f) { return f.sensors.sonar[body::Sonar::index(body::Sonar::Left, 0)]; }
float right(const TouchFrame& f) { return f.sensors.sonar[body::Sonar::index(body::Sonar::Right, 0)]; }

SonarFilterConfig everyFrame() {
  SonarFilterConfig c;
  c.samplePeriodCycles = 1;
  return c;
}
}  // namespace

TEST(FilteredTouch, EightOfTenNearReadingsAreAnObstacle) {
  // 7 near readings: not yet; the 8th makes it (the far ones are dropouts, §6.16).
  std::vector<std::pair<float, float>> r = {{0.4f, 2.0f}, {2.5f, 2.0f}, {0.42f, 2.0f}, {0.41f, 2.0f},
                                            {0.39f, 2.0f}, {2.5f, 2.0f}, {0.4f, 2.0f},  {0.43f, 2.0f},
                                            {0.4f, 2.0f},  {0.44f, 2.0f}};
  FilteredTouch t(std::make_unique<ScriptedTouch>(r), everyFrame());
  for (int i = 0; i < 9; ++i) {
    const TouchFrame f = t.read();
    EXPECT_EQ(left(f), body::Sonar::MAX_RANGE) << "frame " << i;
    EXPECT_EQ(right(f), body::Sonar::MAX_RANGE);
  }
  const TouchFrame f = t.read();
  EXPECT_NEAR(left(f), 0.405f, 1e-5);  // median of the 8 near readings
  EXPECT_EQ(right(f), body::Sonar::MAX_RANGE);
  EXPECT_EQ(f.sensors.jointAngles[3], 0.7f) << "everything but the sonar passes through";
  EXPECT_EQ(f.sensors.sonar[body::Sonar::index(body::Sonar::Left, 1)], 1.5f) << "later echoes pass through";
}

TEST(FilteredTouch, ThreeDropoutsInTenClearTheObstacle) {
  std::vector<std::pair<float, float>> r(10, {0.5f, 0.5f});
  for (int i = 0; i < 3; ++i) r.push_back({2.54f, 0.5f});
  FilteredTouch t(std::make_unique<ScriptedTouch>(r), everyFrame());
  TouchFrame f;
  for (int i = 0; i < 12; ++i) f = t.read();
  EXPECT_NEAR(left(f), 0.5f, 1e-6);  // 2 dropouts: still there
  f = t.read();
  EXPECT_EQ(left(f), body::Sonar::MAX_RANGE);  // 3: gone
  EXPECT_NEAR(right(f), 0.5f, 1e-6);
}

TEST(FilteredTouch, TheStuckSensorValueIsNotAnObstacle) {
  std::vector<std::pair<float, float>> r(12, {body::Sonar::ERROR_VALUE, 0.3f});
  FilteredTouch t(std::make_unique<ScriptedTouch>(r), everyFrame());
  TouchFrame f;
  for (int i = 0; i < 12; ++i) f = t.read();
  EXPECT_EQ(left(f), body::Sonar::MAX_RANGE);
  EXPECT_NEAR(right(f), 0.3f, 1e-6);
}

TEST(FilteredTouch, SamplesOncePerSonarPeriod) {
  // A reading per DCM cycle but the sonar only updates every 10: 8 near samples take 71 frames
  // (samples at frames 1, 11, ..., 71), not 8.
  std::vector<std::pair<float, float>> r(200, {0.4f, 2.0f});
  FilteredTouch t(std::make_unique<ScriptedTouch>(r));
  int firstObstacle = -1;
  for (int i = 1; i <= 100 && firstObstacle < 0; ++i)
    if (left(t.read()) < 1.0f) firstObstacle = i;
  EXPECT_EQ(firstObstacle, 71);
}

TEST(FilteredTouch, BadConfigNamesTheKey) {
  SonarFilterConfig c;
  c.needed = 11;
  try {
    validate(c);
    ADD_FAILURE();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("touch.sonar_needed"), std::string::npos);
  }
}
