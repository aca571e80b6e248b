// The runswift executable as a user runs it: offline with Null seams, stopped by SIGINT; and
// its refusals of bad configuration, each naming what and where, with a non-zero exit.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fcntl.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "utils/time.hpp"
#include "../support/TextFile.hpp"
#include "../support/TestDir.hpp"

namespace fs = std::filesystem;

namespace {

struct Result {
  int exitCode = -1;
  std::string out, err;
};

using testsupport::readText;

class RunswiftProcess : public ::testing::Test {
 protected:
  void SetUp() override {
    bin_ = RUNSWIFT_BIN;  // the path of the runswift target, from CMake
    dir_ = testsupport::freshTestDir("rs-proc", "config");
  }
  void TearDown() override { fs::remove_all(dir_); }

  // Runs runswift; if sigintAfterUs > 0 sends SIGINT then. Waits at most 20 s.
  Result run(std::vector<std::string> args, rstime::Microseconds sigintAfterUs = 0) {
    std::vector<std::string> full = {bin_, "--config-dir", (dir_ / "config").string(), "--robot",
                                     "testbot", "--debug.logpath", (dir_ / "log").string(),
                                     "--speech.output", "log"};
    full.insert(full.end(), args.begin(), args.end());
    const pid_t pid = fork();
    if (pid == 0) {
      const int o = open((dir_ / "out").c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      const int e = open((dir_ / "err").c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      dup2(o, 1);
      dup2(e, 2);
      std::vector<char*> argv;
      for (auto& a : full) argv.push_back(a.data());
      argv.push_back(nullptr);
      execv(argv[0], argv.data());
      _exit(127);
    }
    const rstime::Microseconds start = rstime::nowUs();
    bool signalled = false;
    int status = 0;
    while (true) {
      const pid_t r = waitpid(pid, &status, WNOHANG);
      if (r == pid) break;
      const rstime::Microseconds now = rstime::nowUs() - start;
      if (sigintAfterUs > 0 && !signalled && now >= sigintAfterUs) {
        kill(pid, SIGINT);
        signalled = true;
      }
      if (now > 20'000'000) {
        kill(pid, SIGKILL);
        waitpid(pid, &status, 0);
        ADD_FAILURE() << "runswift did not exit within 20 s";
        break;
      }
      rstime::sleepForUs(10'000);
    }
    Result res;
    res.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    res.out = readText(dir_ / "out");
    res.err = readText(dir_ / "err");
    return res;
  }

  std::string bin_;
  fs::path dir_;
};

}  // namespace

TEST_F(RunswiftProcess, RunsOfflineUntilSigintAndExitsZero) {
  const Result r = run({"--touch", "Null", "--effector", "Null", "--camera", "none"}, 1'500'000);
  EXPECT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.out.find("motion"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("perception"), std::string::npos) << r.out;
  // Both threads ran and met on the blackboard.
  EXPECT_EQ(r.out.find("published 0 sensor frames"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("published 0 action commands"), std::string::npos) << r.out;
}

TEST_F(RunswiftProcess, ShutdownTimeStopsIt) {
  const Result r = run({"--touch", "Null", "--effector", "Null", "--camera", "none",
                        "--debug.shutdowntime", "0.5"});
  EXPECT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.out.find("runswift ran for"), std::string::npos);
}

TEST_F(RunswiftProcess, HelpListsEveryOptionWithItsDefault) {
  const Result r = run({"--help"});
  EXPECT_EQ(r.exitCode, 0);
  for (const char* s : {"--player.number arg (=2)", "--player.team arg (=19)", "--debug.log arg",
                        "--motion.touch arg (=Agent)", "--speech.output", "--config-dir"})
    EXPECT_NE(r.out.find(s), std::string::npos) << s << "\n" << r.out;
}

TEST_F(RunswiftProcess, UnknownKeyInConfigFileExitsNonZeroNamingFileLineKey) {
  std::ofstream(dir_ / "config" / "testbot.cfg") << "[player]\nnumber=3\n[motion]\ntuch=Null\n";
  const Result r = run({"--touch", "Null", "--effector", "Null"});
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(r.err.find("testbot.cfg:4"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("motion.tuch"), std::string::npos) << r.err;
}

TEST_F(RunswiftProcess, BadEnumValueNamesKeyAndItsOrigin) {
  std::ofstream(dir_ / "config" / "runswift.cfg") << "[motion]\ntouch=Robot\n";
  const Result r = run({"--effector", "Null"});
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(r.err.find("motion.touch"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("runswift.cfg:2"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("Robot"), std::string::npos) << r.err;
}

TEST_F(RunswiftProcess, OutOfRangeValueIsRefused) {
  const Result r = run({"--touch", "Null", "--effector", "Null", "--player.number", "12"});
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(r.err.find("player.number (from command line): must be 1..11"), std::string::npos)
      << r.err;
}

TEST_F(RunswiftProcess, MalformedCommandLineValue) {
  const Result r = run({"--debug.shutdowntime", "soon"});
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(r.err.find("command line"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("debug.shutdowntime"), std::string::npos) << r.err;
}
