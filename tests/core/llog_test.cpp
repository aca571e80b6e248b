// llog (§3.2.1): levels, one file per module directory, and that a call below the level
// costs nothing: no argument evaluated, no system call.
#include <gtest/gtest.h>
#include <linux/filter.h>
#include <linux/seccomp.h>
#include <sys/prctl.h>
#include <sys/syscall.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstddef>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "UnderEmulator.hpp"
#include "utils/llog.hpp"
#include "../support/TextFile.hpp"

namespace fs = std::filesystem;

namespace {
using testsupport::readText;

int g_evaluations = 0;
int sideEffect() { return ++g_evaluations; }

// Kill the process on any system call except exit_group.
void forbidSyscalls() {
  sock_filter filter[] = {
      BPF_STMT(BPF_LD | BPF_W | BPF_ABS, offsetof(seccomp_data, nr)),
      BPF_JUMP(BPF_JMP | BPF_JEQ | BPF_K, __NR_exit_group, 0, 1),
      BPF_STMT(BPF_RET | BPF_K, SECCOMP_RET_ALLOW),
      BPF_STMT(BPF_RET | BPF_K, SECCOMP_RET_KILL_PROCESS),
  };
  sock_fprog prog{static_cast<unsigned short>(sizeof filter / sizeof filter[0]), filter};
  if (prctl(PR_SET_NO_NEW_PRIVS, 1, 0, 0, 0) != 0) _exit(90);
  if (syscall(SYS_seccomp, SECCOMP_SET_MODE_FILTER, 0, &prog) != 0) _exit(91);
}

// Runs `body` in a child under the syscall ban; returns the wait status.
template <typename F>
int runWithoutSyscalls(F body) {
  const pid_t pid = fork();
  if (pid == 0) {
    forbidSyscalls();
    body();
    syscall(SYS_exit_group, 0);
  }
  int status = 0;
  waitpid(pid, &status, 0);
  return status;
}
}  // namespace

class LlogTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("rs-llog-" + std::to_string(getpid()));
    fs::remove_all(dir_);
    rslog::configure({rslog::Level::INFO, dir_.string(), false});
  }
  void TearDown() override {
    rslog::flush();
    rslog::setLevel(rslog::Level::SILENT);
    fs::remove_all(dir_);
  }
  fs::path dir_;
};

TEST_F(LlogTest, LevelNamesRoundTrip) {
  for (const char* n : {"SILENT", "QUIET", "ERROR", "WARNING", "INFO", "VERBOSE", "DEBUG1",
                        "DEBUG2", "DEBUG3"}) {
    const auto l = rslog::levelFromName(n);
    ASSERT_TRUE(l.has_value()) << n;
    EXPECT_EQ(rslog::levelName(*l), n);
  }
  EXPECT_FALSE(rslog::levelFromName("LOUD").has_value());
}

TEST_F(LlogTest, OnlyLevelsAtOrAboveTheCurrentOneAreEnabled) {
  rslog::setLevel(rslog::Level::WARNING);
  EXPECT_TRUE(rslog::enabled(rslog::Level::ERROR));
  EXPECT_TRUE(rslog::enabled(rslog::Level::WARNING));
  EXPECT_FALSE(rslog::enabled(rslog::Level::INFO));
  EXPECT_FALSE(rslog::enabled(rslog::Level::DEBUG3));
  rslog::setLevel(rslog::Level::SILENT);
  EXPECT_FALSE(rslog::enabled(rslog::Level::QUIET));
  EXPECT_FALSE(rslog::enabled(rslog::Level::ERROR));
  rslog::setLevel(rslog::Level::DEBUG3);
  EXPECT_TRUE(rslog::enabled(rslog::Level::DEBUG3));
  EXPECT_FALSE(rslog::enabled(rslog::Level::SILENT));  // SILENT is never a message level
}

TEST_F(LlogTest, LinesGoToTheFileOfTheirModuleDirectory) {
  llog(INFO) << "hello " << 42;
  llog(DEBUG1) << "too detailed";
  rslog::flush();
  // This file is tests/core/llog_test.cpp: its module is "core".
  const std::string text = readText(dir_ / "core.log");
  EXPECT_NE(text.find("INFO hello 42"), std::string::npos) << text;
  EXPECT_EQ(text.find("too detailed"), std::string::npos) << text;
  EXPECT_EQ(rslog::moduleOf("/src/robot/perception/vision/Ball.cpp"), "vision");
  EXPECT_EQ(rslog::moduleOf("main.cpp"), "runswift");
}

TEST_F(LlogTest, SuppressedCallsDoNotEvaluateTheirArguments) {
  rslog::setLevel(rslog::Level::WARNING);
  g_evaluations = 0;
  for (int i = 0; i < 100; ++i) llog(DEBUG2) << sideEffect();
  EXPECT_EQ(g_evaluations, 0);
  llog(ERROR) << sideEffect();
  EXPECT_EQ(g_evaluations, 1);
}

TEST_F(LlogTest, SuppressedCallsMakeNoSystemCall) {
  // Under a user-mode emulator (QEMU runs the robot build's tests here) there is no filter to
  // install: qemu-i386 7.2 answers the guest's seccomp() with ENOSYS (it cannot hand a guest's
  // filter of i386 system call numbers to the x86-64 kernel, and the filter would also hold the
  // emulator's own calls), so the child exits 91 and nothing would be measured.
  const std::string emulator = testsupport::userModeEmulator();
  if (!emulator.empty())
    GTEST_SKIP() << "under the user-mode emulator " << emulator
                 << ": it does not implement seccomp() (ENOSYS), so no system call can be caught";
  rslog::setLevel(rslog::Level::ERROR);
  // The detector works: a write() in the child kills it.
  const int control = runWithoutSyscalls([] {
    const char c = 'x';
    [[maybe_unused]] auto r = write(2, &c, 1);
  });
  ASSERT_TRUE(WIFSIGNALED(control)) << "seccomp did not catch a write";
  ASSERT_EQ(WTERMSIG(control), SIGSYS);

  const int status = runWithoutSyscalls([] {
    for (int i = 0; i < 100000; ++i) {
      llog(INFO) << "suppressed " << i << ' ' << std::string(200, 'x');
      llog(DEBUG3) << 3.14 << "also suppressed";
    }
  });
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0)
      << "a suppressed llog call made a system call (status " << status << ")";
}

TEST_F(LlogTest, ThreadCapLimitsOnlyThatThread) {
  rslog::setLevel(rslog::Level::DEBUG3);
  bool capped = true, errorAllowed = false;
  std::thread t([&] {
    rslog::setThreadMaxLevel(rslog::Level::ERROR);
    capped = !rslog::enabled(rslog::Level::INFO);
    errorAllowed = rslog::enabled(rslog::Level::ERROR);
  });
  t.join();
  EXPECT_TRUE(capped);
  EXPECT_TRUE(errorAllowed);
  EXPECT_TRUE(rslog::enabled(rslog::Level::INFO));  // this thread is not capped
}

TEST_F(LlogTest, ManyThreadsLogCompleteLines) {
  constexpr int kThreads = 4, kLines = 200;
  std::vector<std::thread> ts;
  for (int t = 0; t < kThreads; ++t)
    ts.emplace_back([t] {
      for (int i = 0; i < kLines; ++i) llog(INFO) << "thread " << t << " line " << i << " end";
    });
  for (auto& t : ts) t.join();
  rslog::flush();
  std::ifstream in(dir_ / "core.log");
  std::string line;
  int count = 0;
  while (std::getline(in, line)) {
    if (line.find("thread ") == std::string::npos) continue;
    EXPECT_EQ(line.substr(line.size() - 3), "end") << line;
    ++count;
  }
  EXPECT_EQ(count + static_cast<int>(rslog::droppedLines()), kThreads * kLines);
}

// Issue 20: the robot's log folder is a small RAM disk, and it grew without bound. Each module
// file is capped: a full one becomes <module>.log.1 and a new one is started, across runs too.
TEST_F(LlogTest, EachModuleFileIsCappedAndRotatedOnce) {
  rslog::configure({rslog::Level::INFO, dir_.string(), false, 2000});
  for (int i = 0; i < 400; ++i) {
    llog(INFO) << "line " << i << " of the cap test, padded to about fifty bytes";
    if (i % 50 == 0) rslog::flush();
  }
  rslog::flush();
  const auto size = [&](const char* name) { return fs::exists(dir_ / name) ? fs::file_size(dir_ / name) : 0; };
  EXPECT_LE(size("core.log"), 2000u);
  EXPECT_GT(size("core.log.1"), 0u) << "the full file was kept once";
  EXPECT_LE(size("core.log.1"), 2000u);
  EXPECT_FALSE(fs::exists(dir_ / "core.log.2"));
  EXPECT_NE(readText(dir_ / "core.log").find("line 399 "), std::string::npos) << "the newest lines are kept";

  // A new run (configure again) appending to a full file starts it anew first.
  rslog::configure({rslog::Level::INFO, dir_.string(), false, 100});
  llog(INFO) << "after the restart";
  rslog::flush();
  EXPECT_LE(size("core.log"), 100u);
  EXPECT_NE(readText(dir_ / "core.log").find("after the restart"), std::string::npos);
}
