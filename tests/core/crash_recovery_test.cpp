// Issue 20: every module recovers from a crash, tested by the fault-injection option
// (debug.crash=MODULE:signal|exception:N) in the real runswift process rather than by hand.
// The network threads are the hard case: a SIGSEGV lands while they wait inside Boost.Asio,
// and a module rebuilt on that thread crashed again at once, for ever (the game stayed
// INITIAL); they now go on on a fresh thread.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <vector>

#include "../support/ChildProcess.hpp"
#include "../support/RunswiftSummary.hpp"
#include "../support/TextFile.hpp"
#include "../network/NetTestUtil.hpp"
#include "UnderEmulator.hpp"
#include "../support/TestDir.hpp"

extern char** environ;
namespace fs = std::filesystem;

namespace {

using Child = testsupport::ChildProcess;

using testsupport::threadRows;

class CrashRecovery : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = testsupport::freshTestDir("rs-crash", "config");
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::vector<std::string> runswift(const std::string& tag, std::vector<std::string> extra) const {
    std::vector<std::string> a = {RUNSWIFT_BIN, "--config-dir", (dir_ / "config").string(), "--robot", "testbot",
                                  "--touch", "Null", "--effector", "Null", "--camera", "none",
                                  "--debug.logpath", (dir_ / ("log-" + tag)).string(), "--speech.output", "log"};
    a.insert(a.end(), extra.begin(), extra.end());
    return a;
  }

  fs::path dir_;
};

}  // namespace

// Motion and Perception, each broken once (both by an exception, then both by a signal): rebuilt
// once, ticking again afterwards, and the process ends normally.
namespace {
void expectBothRecover(const std::vector<std::string>& args, const fs::path& out, double seconds) {
  Child rs(args, out);
  ASSERT_TRUE(rs.started());
  ASSERT_EQ(rs.wait(60'000), 0) << rs.output();
  const auto rows = threadRows(rs.output());
  ASSERT_TRUE(rows.count("motion") && rows.count("perception")) << rs.output();
  EXPECT_EQ(rows.at("motion").restarts, 1u) << rs.output();
  EXPECT_EQ(rows.at("perception").restarts, 1u) << rs.output();
  // Motion ticks at 100 Hz and Perception at 30 Hz: most of them after the crash.
  EXPECT_GT(rows.at("motion").ticks, static_cast<unsigned long long>(40 * seconds)) << rs.output();
  EXPECT_GT(rows.at("perception").ticks, 30u) << rs.output();
}

// Under QEMU (the robot build's tests here) Perception's first construction takes ~3.5 s, not
// ~60 ms: its field-line distance map (localisation/FieldLineMap) is ~2 million x87 float
// operations, which QEMU emulates in software. The run is longer there, so that Perception
// still ticks its 10 times before the crash and 30 after it.
double runSeconds() { return testsupport::userModeEmulator().empty() ? 2.5 : 8.0; }
}  // namespace

TEST_F(CrashRecovery, MotionAndPerceptionRecoverFromAnInjectedException) {
  const double s = runSeconds();
  expectBothRecover(runswift("mp", {"--debug.crash", "motion:exception:30,perception:exception:10",
                                    "--debug.shutdowntime", std::to_string(s), "--debug.gamecontroller", "false",
                                    "--debug.naotransmitter", "false", "--debug.naoreceiver", "false"}),
                    dir_ / "mp.out", s);
}

TEST_F(CrashRecovery, MotionAndPerceptionRecoverFromAnInjectedSignal) {
  // QEMU's user-mode i386 emulation (7.2 here) keeps one GDT for all of a process's threads:
  // each thread's set_thread_area() writes its TLS base into the same entry, and a signal
  // handler's return (sigreturn) reloads %gs from that entry, i.e. with the TLS of the newest
  // thread. A debug.crash timer that fires between two of Perception's short ticks (the handler
  // returns) leaves Perception on another thread's thread-locals: its std::this_thread::get_id()
  // is another's ("section 'perception' written by a second thread", rebuilt for ever) and the
  // next SIGSEGV jumps to another thread's recovery point or kills the process. A kernel keeps
  // each thread's TLS descriptors its own (it loads them at every switch), so a robot has no such
  // thing. tests/deploy/tls_after_signal.c reproduces it in 40 lines (i386 under QEMU: another
  // thread's TLS after the handler returns; x86-64 natively: its own).
  const std::string emulator = testsupport::userModeEmulator();
  if (!emulator.empty())
    GTEST_SKIP() << "under the user-mode emulator " << emulator
                 << ": a signal handler's return gives the thread the newest thread's TLS (QEMU keeps one GDT "
                    "for all threads), so an injected SIGSEGV that lands between ticks breaks the process";
  expectBothRecover(runswift("mp", {"--debug.crash", "motion:signal:30,perception:signal:10", "--debug.shutdowntime",
                                    "2.5", "--debug.gamecontroller", "false", "--debug.naotransmitter", "false",
                                    "--debug.naoreceiver", "false"}),
                    dir_ / "mp.out", 2.5);
}

TEST_F(CrashRecovery, ABadDebugCrashValueIsRefused) {
  for (const char* bad : {"nosuchthread:signal", "motion:explode", "motion:signal:x", "motion"}) {
    Child rs(runswift("bad", {"--debug.crash", bad}), dir_ / "bad.out");
    ASSERT_TRUE(rs.started());
    EXPECT_EQ(rs.wait(20'000), 2) << bad << "\n" << rs.output();
    EXPECT_NE(rs.output().find("debug.crash"), std::string::npos) << rs.output();
  }
}

// The three network threads crash (a SIGSEGV inside Asio's wait, ~0.5 s in) in two robots;
// afterwards both still follow the GameController to PLAYING and hear each other.
TEST_F(CrashRecovery, TheNetworkThreadsRecoverFromASignalInsideAsio) {
  const std::uint16_t teamPort = nettest::freeUdpPort(), gcPort = nettest::freeUdpPort();
  {
    std::ofstream script(dir_ / "game.gcs");
    script << "teams 19 1\nplayers 3\nstate READY\nat 1.5 state SET\nat 2.0 state PLAYING\nat 30 end\n";
  }
  std::vector<std::unique_ptr<Child>> robots;
  for (int player : {2, 3}) {
    const std::string p = std::to_string(player);
    robots.push_back(std::make_unique<Child>(
        runswift("net" + p, {"--player.number", p, "--transmitter.address",
                             "127.255.255.255", "--transmitter.port", std::to_string(teamPort),
                             "--gamecontroller.port", std::to_string(gcPort), "--debug.crash",
                             "gamecontroller:signal:5,naoreceiver:signal:5,naotransmitter:signal:2",
                             "--debug.shutdowntime", "4.5", "--debug.perception", "false", "--debug.log", "INFO"}),
        dir_ / ("robot" + p + ".out")));
    ASSERT_TRUE(robots.back()->started());
  }
  Child sender({GC_SENDER, "--script", (dir_ / "game.gcs").string(), "--address", "127.255.255.255", "--port",
                std::to_string(gcPort), "--return-port", std::to_string(nettest::freeUdpPort())},
               dir_ / "sender.out");
  ASSERT_TRUE(sender.started());

  for (auto& r : robots) {
    ASSERT_EQ(r->wait(60'000), 0) << r->output();
    const std::string out = r->output();
    const auto rows = threadRows(out);
    for (const char* thread : {"gamecontroller", "naoreceiver", "naotransmitter"}) {
      ASSERT_TRUE(rows.count(thread)) << thread << "\n" << out;
      EXPECT_EQ(rows.at(thread).restarts, 1u) << thread << ": rebuilt once, then stays up\n" << out;
    }
    const std::string log = testsupport::readText(dir_ / ("log-net" + std::to_string(&r - &robots[0] + 2)) / "thread.log");
    EXPECT_NE(log.find("gamecontroller: continuing on a fresh thread"), std::string::npos) << log;
    const auto game = testsupport::gameLine(out);
    ASSERT_TRUE(game) << out;
    EXPECT_EQ(game->state, "PLAYING") << "the state changed after the crash\n" << out;
    // The team-mate sends at 5 Hz for ~4 s; before the crashes (~0.5 s) at most ~3 of them.
    EXPECT_GE(game->teamPackets, 8u) << out;
  }
}
