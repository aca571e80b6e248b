// A child process for the tests that run the real binaries (runswift, dcmhost, gc_sender): its
// stdout and stderr go to a file; it is SIGKILLed and reaped if still running when destroyed.
// One copy for every such test (three had their own).
#pragma once

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "TextFile.hpp"

extern char** environ;

namespace testsupport {

class ChildProcess {
 public:
  ChildProcess(std::vector<std::string> argv, const std::filesystem::path& out) : out_(out) {
    posix_spawn_file_actions_t fa;
    posix_spawn_file_actions_init(&fa);
    posix_spawn_file_actions_addopen(&fa, 1, out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_adddup2(&fa, 1, 2);
    std::vector<char*> args;
    for (auto& a : argv) args.push_back(a.data());
    args.push_back(nullptr);
    if (::posix_spawn(&pid_, args[0], &fa, nullptr, args.data(), environ) != 0) pid_ = -1;
    posix_spawn_file_actions_destroy(&fa);
  }
  ~ChildProcess() {
    if (pid_ > 0 && status_ < 0) {
      ::kill(pid_, SIGKILL);
      ::waitpid(pid_, nullptr, 0);
    }
  }
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  bool started() const { return pid_ > 0; }
  pid_t pid() const { return pid_; }
  void signal(int sig) const { ::kill(pid_, sig); }
  // Exit code, or 128 + signal; -1 if still running after timeoutMs (a bound, not a timing:
  // the runs end themselves).
  int wait(int timeoutMs) {
    const auto end = std::chrono::steady_clock::now() + std::chrono::milliseconds(timeoutMs);
    while (status_ < 0 && !reap(WNOHANG) && std::chrono::steady_clock::now() < end)
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    return status_;
  }
  // Still running (reaps it if it has ended).
  bool running() { return status_ < 0 && !reap(WNOHANG); }
  // Waits for the end, however long.
  int wait() {
    while (status_ < 0 && !reap(0)) {
    }
    return status_;
  }
  std::string output() const { return readText(out_); }

 private:
  bool reap(int flags) {
    int st = 0;
    const pid_t r = ::waitpid(pid_, &st, flags);
    if (r == pid_) {
      status_ = WIFEXITED(st) ? WEXITSTATUS(st) : 128 + WTERMSIG(st);
      return true;
    }
    if (r < 0 && errno != EINTR) status_ = 255;  // not our child any more: never spin
    return r < 0 && errno != EINTR;
  }

  pid_t pid_ = -1;
  int status_ = -1;
  std::filesystem::path out_;
};

}  // namespace testsupport
