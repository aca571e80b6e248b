// The robot's CommandRunner really starts shell commands, without waiting for them.
#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <thread>

#include "core/SystemCommandRunner.hpp"

using namespace libagent;

TEST(SystemCommandRunner, SubstitutesThePid) {
  SystemCommandConfig c;
  c.stopRunswift = "kill {pid}; echo {pid}";
  EXPECT_EQ(commandLine(c, {SystemCommand::StopRunswift, 1234}), "kill 1234; echo 1234");
  EXPECT_EQ(commandLine(c, {SystemCommand::RestartNaoqi, 0}), "/sbin/init a");
  EXPECT_EQ(commandLine(c, {SystemCommand::FlashAll, 0}), "/sbin/init b");
  EXPECT_EQ(commandLine(c, {SystemCommand::FlashChestBoard, 0}), "/sbin/init c");
}

// Issue 20: "kill -1" signals every process the user may signal, "kill 0" the caller's group.
TEST(SystemCommandRunner, NeverFillsThePidWithOneThatIsNotPositive) {
  SystemCommandConfig c;
  EXPECT_EQ(commandLine(c, {SystemCommand::StopRunswift, -1}), "");
  EXPECT_EQ(commandLine(c, {SystemCommand::StopRunswift, 0}), "");
  EXPECT_EQ(commandLine(c, {SystemCommand::StopRunswift, -4242}), "");
  EXPECT_EQ(commandLine(c, {SystemCommand::StopRunswift, 4242}), "kill 4242");
  c.halt = "echo {pid}";  // any command line with a pid, not only stop_runswift
  EXPECT_EQ(commandLine(c, {SystemCommand::Halt, 0}), "");
}

TEST(SystemCommandRunner, RunsTheCommandAndReturnsAtOnce) {
  const auto dir = std::filesystem::temp_directory_path() / ("la-cmd-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  SystemCommandConfig c;
  c.restartNetworking = "sleep 0.3; echo done > " + (dir / "net").string();
  c.halt = "";  // configured off: nothing runs
  SystemCommandRunner runner(c);
  const auto t0 = std::chrono::steady_clock::now();
  runner.run({SystemCommand::RestartNetworking, 0});
  runner.run({SystemCommand::Halt, 0});
  EXPECT_LT(std::chrono::steady_clock::now() - t0, std::chrono::milliseconds(200)) << "the DCM thread must not wait";
  EXPECT_EQ(runner.pending(), 1u);
  for (int i = 0; i < 100 && !std::filesystem::exists(dir / "net"); ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  std::ifstream f(dir / "net");
  std::string word;
  f >> word;
  EXPECT_EQ(word, "done");
  for (int i = 0; i < 50 && runner.pending() > 0; ++i) std::this_thread::sleep_for(std::chrono::milliseconds(20));
  EXPECT_EQ(runner.pending(), 0u) << "finished children are reaped";
  std::filesystem::remove_all(dir);
}
