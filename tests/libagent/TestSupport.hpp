// Shared helpers of the libagent tests: unique IPC names (tests run concurrently), a DCM host
// loading the built libagent.so, and child processes (the fake runswift).
#pragma once

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <stdexcept>
#include <string>
#include <vector>

#include "DcmHost.hpp"
#include "block/BlockNames.hpp"

namespace testsupport {

// "/libagent-test-<pid>-<n>-memory" / "-semaphore": unique per test and per process.
inline agentblock::BlockNames uniqueNames(const std::string& tag) {
  static std::atomic<int> counter{0};
  const std::string base = "/la-" + tag + "-" + std::to_string(::getpid()) + "-" + std::to_string(counter++);
  return {base + "-memory", base + "-semaphore"};
}

inline dcmhost::DcmHostConfig hostConfig(const std::string& tag, dcmhost::HostClock clock = dcmhost::HostClock::Fast) {
  dcmhost::DcmHostConfig c;
  c.agentLibrary = LIBAGENT_PATH;
  c.agent.names = uniqueNames(tag);
  c.clock = clock;
  return c;
}

// A child process; killed (SIGKILL) and reaped on destruction if still running.
class Child {
 public:
  Child(const std::vector<std::string>& args, bool captureStderr) {
    std::vector<char*> argv;
    std::vector<std::string> copy = args;
    for (auto& a : copy) argv.push_back(a.data());
    argv.push_back(nullptr);
    posix_spawn_file_actions_t fa;
    posix_spawn_file_actions_init(&fa);
    int errPipe[2] = {-1, -1};
    if (captureStderr) {
      if (::pipe(errPipe) != 0) throw std::runtime_error("pipe");
      posix_spawn_file_actions_adddup2(&fa, errPipe[1], 2);
      posix_spawn_file_actions_addclose(&fa, errPipe[0]);
    }
    posix_spawn_file_actions_addopen(&fa, 1, "/dev/null", O_WRONLY, 0);
    const int rc = ::posix_spawn(&pid_, argv[0], &fa, nullptr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&fa);
    if (captureStderr) {
      ::close(errPipe[1]);
      errFd_ = errPipe[0];
    }
    if (rc != 0) throw std::runtime_error("cannot start " + args[0]);
  }
  ~Child() {
    if (pid_ > 0 && !reaped_) {
      ::kill(pid_, SIGKILL);
      wait();
    }
    if (errFd_ >= 0) ::close(errFd_);
  }
  Child(const Child&) = delete;
  Child& operator=(const Child&) = delete;

  pid_t pid() const { return pid_; }
  void kill(int sig = SIGKILL) { ::kill(pid_, sig); }
  // Waits for the child to end; its exit code, or 128 + signal.
  int wait() {
    if (reaped_) return status_;
    int st = 0;
    while (::waitpid(pid_, &st, 0) < 0 && errno == EINTR) {
    }
    reaped_ = true;
    status_ = WIFEXITED(st) ? WEXITSTATUS(st) : 128 + WTERMSIG(st);
    return status_;
  }
  bool running() {
    if (reaped_) return false;
    int st = 0;
    const pid_t r = ::waitpid(pid_, &st, WNOHANG);
    if (r == 0) return true;
    reaped_ = true;
    status_ = WIFEXITED(st) ? WEXITSTATUS(st) : 128 + WTERMSIG(st);
    return false;
  }
  std::string stderrText() {
    std::string out;
    if (errFd_ < 0) return out;
    char buf[512];
    for (ssize_t n; (n = ::read(errFd_, buf, sizeof buf)) > 0;) out.append(buf, static_cast<std::size_t>(n));
    return out;
  }

 private:
  pid_t pid_ = -1;
  int errFd_ = -1;
  bool reaped_ = false;
  int status_ = -1;
};

inline std::vector<std::string> fakeRunswiftArgs(const agentblock::BlockNames& n) {
  return {FAKE_RUNSWIFT_PATH, "--shm", n.shm, "--sem", n.sem, "--timeout-ms", "3000"};
}

}  // namespace testsupport
