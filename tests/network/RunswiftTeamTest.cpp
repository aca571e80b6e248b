// Two real runswift processes (offline seams) and the project's GameController sender on
// loopback: both follow the GameController's states and score, and each hears its team-mate
// at the transmitter's 5 Hz (§3.4.1, §3.4.2), all through the threads main starts.
// Without the Perception thread: under QEMU (the robot build's tests, issue 19) Perception's first
// construction is ~2.5 s of CPU (localisation's field-line distance map, in emulated x87), and a
// stop waits for it, so each runswift took ~6.7 s of wall time for its 3.5 s; with the suite's
// other tests beside it (ctest -j2, or two copies at once) the four processes overran the 20 s
// wait, no output yet (10 of 10 pairs of copies failed so; without Perception 0.17 s of CPU and
// 3.9 s of wall time a runswift). The team's packets come from the network threads alone.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <cstdio>
#include <sstream>
#include <string>
#include <vector>

#include "../support/ChildProcess.hpp"
#include "../support/RunswiftSummary.hpp"
#include "NetTestUtil.hpp"

extern char** environ;
namespace fs = std::filesystem;

namespace {

using Child = testsupport::ChildProcess;

}  // namespace

TEST(RunswiftTeam, TwoRobotsFollowTheGameControllerAndHearEachOther) {
  const fs::path dir = fs::temp_directory_path() / ("rs-team-" + std::to_string(getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir / "config");
  const std::uint16_t teamPort = nettest::freeUdpPort(), gcPort = nettest::freeUdpPort();
  {
    std::ofstream script(dir / "game.gcs");
    script << "teams 19 1\nplayers 3\nstate READY\nat 0.6 state SET\nat 1.2 state PLAYING\n"
              "at 1.4 goal 19\nat 30 end\n";
  }
  std::vector<std::unique_ptr<Child>> robots;
  for (int player : {2, 3}) {
    const std::string p = std::to_string(player);
    robots.push_back(std::make_unique<Child>(
        std::vector<std::string>{RUNSWIFT_BIN, "--config-dir", (dir / "config").string(),
                                 "--robot", "testbot" + p, "--touch", "Null", "--effector", "Null",
                                 "--camera", "none", "--player.number", p,
                                 "--transmitter.address", "127.255.255.255",
                                 "--transmitter.port", std::to_string(teamPort),
                                 "--gamecontroller.port", std::to_string(gcPort),
                                 "--debug.logpath", (dir / ("log" + p)).string(),
                                 "--speech.output", "log", "--debug.shutdowntime", "3.5",
                                 // Not Perception: nothing here looks at it, and its start-up is what
                                 // made this test time out under load in the robot build (above).
                                 "--debug.perception", "false"},
        dir / ("robot" + p + ".out")));
    ASSERT_TRUE(robots.back()->started());
  }
  Child sender({GC_SENDER, "--script", (dir / "game.gcs").string(), "--address", "127.255.255.255",
                "--port", std::to_string(gcPort), "--return-port", std::to_string(nettest::freeUdpPort())},
               dir / "sender.out");
  ASSERT_TRUE(sender.started());

  for (auto& r : robots) {
    ASSERT_EQ(r->wait(20'000), 0) << r->output();
    const std::string out = r->output();
    const auto game = testsupport::gameLine(out);
    ASSERT_TRUE(game) << out;
    EXPECT_EQ(game->state, "PLAYING") << out;
    EXPECT_EQ(game->source, "GAMECONTROLLER") << out;
    EXPECT_GE(game->gcPackets, 3u) << out;  // 2 Hz for ~3 s
    // The team-mate's 5 Hz for ~3 s (their start-up overlaps; its own packets are not counted).
    EXPECT_GE(game->teamPackets, 8u) << out;
    EXPECT_LE(game->teamPackets, 25u) << out;
    for (const char* thread : {"gamecontroller", "naotransmitter", "naoreceiver"})
      EXPECT_NE(out.find(thread), std::string::npos) << out;
  }
  fs::remove_all(dir);
}
