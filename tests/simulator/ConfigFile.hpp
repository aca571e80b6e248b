// The simulator settings files the unit tests write (SimConfigTest, RealismUnitsTest): `text`
// in a fresh file under /tmp, and the error loading one gives. One copy for the two suites,
// which each had their own writeTemp and error-of helper.
#pragma once

#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <string>

#include "SimConfig.hpp"

namespace simtest {

// A new file holding `text`; the caller removes it.
inline std::string writeConfigFile(const std::string& text) {
  static int counter = 0;
  const std::string path =
      "/tmp/sim_config_test_" + std::to_string(::getpid()) + "_" + std::to_string(++counter) + ".cfg";
  std::ofstream(path) << text;
  return path;
}

// What sim::loadSimulatorConfig throws (a ConfigError) for a file holding `text`, "" if it
// loads; the file is removed, and its path left in *pathOut for the tests that look for it in
// the message.
inline std::string configError(const std::string& text, std::string* pathOut = nullptr) {
  const std::string path = writeConfigFile(text);
  if (pathOut) *pathOut = path;
  std::string what;
  try {
    sim::loadSimulatorConfig(path);
  } catch (const sim::ConfigError& e) {
    what = e.what();
  }
  std::remove(path.c_str());
  return what;
}

}  // namespace simtest
