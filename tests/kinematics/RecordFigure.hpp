// The kinematics tests record their measured figures (worst IK error, pitch against B-Human...)
// in the test XML, three significant digits, so a run's figures can be read without a debugger.
#pragma once

#include <gtest/gtest.h>

#include <cstdio>
#include <string>

namespace kintest {

inline void recordFigure(const std::string& key, double value) {
  char b[32];
  std::snprintf(b, sizeof b, "%.3g", value);
  ::testing::Test::RecordProperty(key, b);
}

}  // namespace kintest
