// Issue 20: shared-memory blocks left in /dev/shm by a killed simulator were never cleaned up
// (their names carry its pid, so no later simulator reuses them). A simulator with the default
// tag now removes those of simulators that are no longer running, and nothing else.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "../support/TextFile.hpp"

namespace fs = std::filesystem;

TEST(SimulatorStart, RemovesTheBlocksOfSimulatorsThatAreGone) {
  const pid_t child = fork();
  if (child == 0) _exit(0);
  ASSERT_GT(child, 0);
  ASSERT_EQ(waitpid(child, nullptr, 0), child);  // a pid that is certainly not running now
  const std::string dead = std::to_string(child), alive = std::to_string(getpid());
  const fs::path shm = "/dev/shm";
  const std::vector<fs::path> stale = {shm / ("rs-sim-" + dead + "-r0-memory"),
                                       shm / ("sem.rs-sim-" + dead + "-r0-semaphore"),
                                       shm / ("rs-sim-" + dead + "-r0-camera")};
  const std::vector<fs::path> kept = {shm / ("rs-sim-" + alive + "-r9-memory"),   // a live simulator's
                                      shm / ("rs-sim-t" + dead + "-r0-memory"),   // a named tag
                                      shm / ("rs-other-" + dead + "-r0-memory")};  // not the simulator's
  for (const auto& p : stale) std::ofstream(p.string()) << "x";
  for (const auto& p : kept) std::ofstream(p.string()) << "x";

  const fs::path dir = fs::temp_directory_path() / ("rs-stale-" + alive);
  fs::create_directories(dir);
  std::ofstream(dir / "none.scn") << "[scenario]\nduration = 0.05\n[robot]\nrunswift = none\n";
  const std::string cmd = std::string(SIMULATOR_BIN) + " --scenario " + (dir / "none.scn").string() +
                          " --run-dir " + (dir / "run").string() + " > " + (dir / "out").string() + " 2>&1";
  const int rc = std::system(cmd.c_str());
  const std::string text = testsupport::readText(dir / "out");
  EXPECT_EQ(rc, 0) << text;
  for (const auto& p : stale) EXPECT_FALSE(fs::exists(p)) << p << " was left behind";
  for (const auto& p : kept) {
    EXPECT_TRUE(fs::exists(p)) << p << " was not the sweep's to remove";
    fs::remove(p);
  }
  for (const auto& p : stale) fs::remove(p);
  fs::remove_all(dir);
}
