// Issue 20 item 3: runswift re-attaches when libagent restarts. The connection used to be made
// once per process: after NaoQi (or the simulator) restarted, Motion threw for ever and the
// robot stayed limp. Two paths, both with the real runswift:
//   - libagent unloaded and loaded again (NaoQi restarted cleanly; the old block is unlinked);
//   - libagent's process killed (SIGKILL: the old block stays behind, the next libagent
//     replaces it), as when the simulator or NaoQi is killed.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "../support/ChildProcess.hpp"
#include "TestSupport.hpp"
#include "../support/TextFile.hpp"
#include "../support/TestDir.hpp"

namespace fs = std::filesystem;
using dcmhost::DcmHost;
using dcmhost::DcmHostConfig;
using libagent::AgentMode;

namespace {

using Proc = testsupport::ChildProcess;

class Reattach : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = testsupport::freshTestDir("rs-reattach", "config");
    names_ = testsupport::uniqueNames("reattach");
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::unique_ptr<Proc> startRunswift(const std::vector<std::string>& extra = {}, const std::string& tag = "rs") {
    std::vector<std::string> args{RUNSWIFT_PATH, "--config-dir", (dir_ / "config").string(), "--robot", "testbot",
                                 "--camera", "none", "--debug.perception", "false", "--debug.gamecontroller",
                                 "false", "--debug.naotransmitter", "false", "--debug.naoreceiver", "false",
                                 "--motion.path", std::string(SOURCE_DIR) + "/config/pos", "--agent.shm_name",
                                 names_.shm, "--agent.sem_name", names_.sem, "--debug.logpath",
                                 (dir_ / ("log-" + tag)).string(), "--debug.log", "INFO", "--debug.log.motion", "true",
                                 "--speech.output", "log"};
    args.insert(args.end(), extra.begin(), extra.end());
    return std::make_unique<Proc>(args, dir_ / (tag + ".out"));
  }

  DcmHostConfig hostConfig() const {
    DcmHostConfig c = testsupport::hostConfig("reattach", dcmhost::HostClock::RealTime);
    c.agent.names = names_;
    c.record = false;
    return c;
  }

  std::string log(const std::string& tag = "rs") const {
    return testsupport::readText(dir_ / ("log-" + tag) / "robot.log");  // llog: one file per source folder
  }

  fs::path dir_;
  agentblock::BlockNames names_;
};

// Real-time cycles (10 ms each) until `done`, at most `limit` of them.
template <typename F>
bool runUntil(DcmHost& h, int limit, F done) {
  for (int i = 0; i < limit && !done(); ++i) h.cycle();
  return done();
}

bool controlledBy(const DcmHost& h, pid_t pid) {
  const auto s = h.status();
  return s.mode == AgentMode::Runswift && s.runswiftPid == pid && s.counters.commandsForwarded > 0;
}

}  // namespace

TEST_F(Reattach, AfterLibagentIsUnloadedAndLoadedAgainRunswiftTakesControlOfTheNewBlock) {
  auto first = std::make_unique<DcmHost>(hostConfig());
  auto rs = startRunswift();
  ASSERT_TRUE(runUntil(*first, 3000, [&] { return controlledBy(*first, rs->pid()); })) << rs->output();
  first.reset();  // NaoQi stops: libagent unlinks its block and semaphore

  DcmHost second(hostConfig());
  ASSERT_TRUE(runUntil(second, 3000, [&] { return controlledBy(second, rs->pid()) || !rs->running(); }));
  EXPECT_TRUE(controlledBy(second, rs->pid())) << rs->output() << log();
  EXPECT_TRUE(rs->running());
  rs->signal(SIGTERM);
  second.run(20);
  EXPECT_EQ(rs->wait(), 0) << rs->output();
  // Read after the exit: llog writes its files in the background, all of it by then.
  EXPECT_NE(log().find("attached to libagent's new block"), std::string::npos) << log();
}

TEST_F(Reattach, AfterLibagentsProcessIsKilledRunswiftTakesControlOfTheReplacementBlock) {
  auto dcmhostArgs = [&] {
    // dcmhost flushes its mode-change lines as they happen. (Not through stdbuf: its LD_PRELOAD
    // comes before the ASan runtime, which then refuses to start the sanitizer build's dcmhost.)
    return std::vector<std::string>{DCMHOST_PATH, "--agent", LIBAGENT_PATH, "--clock", "realtime",
                                    "--agent.shm_name", names_.shm, "--agent.sem_name", names_.sem};
  };
  auto first = std::make_unique<Proc>(dcmhostArgs(), dir_ / "dcmhost1.out");
  // The block exists once dcmhost says what it loaded.
  for (int i = 0; i < 2000 && first->output().find("loaded") == std::string::npos; ++i) ::usleep(5000);
  auto rs = startRunswift();
  // dcmhost prints each mode change: "cycle N: NoContact -> Runswift".
  for (int i = 0; i < 3000 && first->output().find("-> Runswift") == std::string::npos; ++i) ::usleep(10'000);
  ASSERT_NE(first->output().find("-> Runswift"), std::string::npos) << first->output() << rs->output();
  first->signal(SIGKILL);  // the block and the semaphore stay behind, unlocked
  first->wait();

  Proc second(dcmhostArgs(), dir_ / "dcmhost2.out");
  for (int i = 0; i < 3000 && second.output().find("-> Runswift") == std::string::npos && rs->running(); ++i)
    ::usleep(10'000);
  EXPECT_NE(second.output().find("-> Runswift"), std::string::npos) << second.output() << rs->output() << log();
  EXPECT_TRUE(rs->running()) << rs->output();
  rs->signal(SIGTERM);
  EXPECT_EQ(rs->wait(), 0) << rs->output();
  second.signal(SIGTERM);
  second.wait();
}

// The robot's other path: after NaoQi restarted, a chest-button start runs a second runswift
// before the orphan has noticed (here its timeout is 5 s). The orphan, finding the new block
// taken, shuts down cleanly instead of running beside the new one.
TEST_F(Reattach, AnOrphanThatFindsTheNewBlockTakenShutsDown) {
  auto first = std::make_unique<DcmHost>(hostConfig());
  auto orphan = startRunswift({"--agent.timeout_ms", "5000"}, "orphan");
  ASSERT_TRUE(runUntil(*first, 3000, [&] { return controlledBy(*first, orphan->pid()); })) << orphan->output();
  first.reset();

  DcmHost second(hostConfig());
  auto fresh = startRunswift({}, "fresh");
  ASSERT_TRUE(runUntil(second, 3000, [&] { return controlledBy(second, fresh->pid()) || !fresh->running(); }));
  ASSERT_TRUE(controlledBy(second, fresh->pid())) << fresh->output() << orphan->output();
  ASSERT_TRUE(runUntil(second, 3000, [&] { return !orphan->running(); })) << "the orphan runs on beside it";
  EXPECT_EQ(orphan->wait(), 0) << orphan->output();
  EXPECT_TRUE(controlledBy(second, fresh->pid())) << "the robot stays with the new runswift";
  EXPECT_TRUE(fresh->running());
  fresh->signal(SIGTERM);
  second.run(20);
  EXPECT_EQ(fresh->wait(), 0) << fresh->output();
  EXPECT_NE(log("orphan").find("this runswift is not needed any more"), std::string::npos) << log("orphan");
}
