// Shared set-up of the tests that run the whole loop: the Simulation with the built libagent.so
// and runswift, IPC names unique per test (tests run side by side), quiet output.
#pragma once

#include <gtest/gtest.h>
#include <unistd.h>

#include <atomic>
#include <filesystem>
#include <mutex>
#include <string>
#include <vector>

#include "Simulation.hpp"
#include "WorldSetup.hpp"

namespace simloop {

// Issue 20: every test's run folder (runswift's logs) used to stay in the temporary directory,
// two dozen per ctest run. They are removed when the test program ends, unless a test failed
// (then they are what to look at).
class RunDirs {
 public:
  ~RunDirs() {
    if (::testing::UnitTest::GetInstance()->Failed()) return;
    std::error_code ec;
    for (const std::string& d : dirs_) std::filesystem::remove_all(d, ec);
  }
  void add(const std::string& d) {
    std::lock_guard<std::mutex> lock(mutex_);
    dirs_.push_back(d);
  }

 private:
  std::mutex mutex_;
  std::vector<std::string> dirs_;
};

inline sim::SimulationOptions options(const std::string& tag) {
  static RunDirs runDirs;
  static std::atomic<int> counter{0};
  sim::SimulationOptions o;
  o.agentLibrary = LIBAGENT_PATH;
  o.runswift = RUNSWIFT_PATH;
  o.sourceDir = SOURCE_DIR;
  o.tag = "t" + tag + "-" + std::to_string(::getpid()) + "-" + std::to_string(counter++);
  o.runDir = (std::filesystem::temp_directory_path() / ("rs-simtest-" + o.tag)).string();
  runDirs.add(o.runDir);
  o.verbose = false;
  o.startupTimeoutS = o.attachTimeoutS = 30;  // a test never waits for ever
  // Tests run side by side: keep each runswift off the network (GameController and team
  // packets from another test's robots must not reach it).
  o.runswiftArgs = {"--debug.gamecontroller", "false", "--debug.naotransmitter", "false",
                    "--debug.naoreceiver", "false", "--debug.offnaotransmitter", "false"};
  return o;
}

inline sim::SimConfig config() { return sim::loadSimulatorConfig(sim::defaultConfigPath()); }

inline sim::Scenario scenario(const std::string& file) {
  return sim::loadScenario(std::string(SOURCE_DIR) + "/config/simulator/scenarios/" + file);
}

}  // namespace simloop
