// Shared set-up of the tests that run the whole loop: the Simulation with the built libagent.so
// and runswift, IPC names unique per test (tests run side by side), quiet output.
#pragma once

#include <unistd.h>

#include <atomic>
#include <filesystem>
#include <string>

#include "Simulation.hpp"
#include "WorldSetup.hpp"

namespace simloop {

inline sim::SimulationOptions options(const std::string& tag) {
  static std::atomic<int> counter{0};
  sim::SimulationOptions o;
  o.agentLibrary = LIBAGENT_PATH;
  o.runswift = RUNSWIFT_PATH;
  o.sourceDir = SOURCE_DIR;
  o.tag = "t" + tag + "-" + std::to_string(::getpid()) + "-" + std::to_string(counter++);
  o.runDir = (std::filesystem::temp_directory_path() / ("rs-simtest-" + o.tag)).string();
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
