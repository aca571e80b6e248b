// A runswift process the simulator started (fork/exec), its output in a log file. It dies with
// the simulator (PR_SET_PDEATHSIG: SIGKILL), so a crashed or killed simulator leaves no runswift
// behind. Linux sends that signal when the *thread* that forked ends: create it from a thread
// that outlives it (the simulator's main thread).
#pragma once

#include <sys/types.h>

#include <string>
#include <vector>

namespace sim {

class RunswiftProcess {
 public:
  // Starts argv[0] with the arguments, stdout and stderr to `logPath`. Throws std::runtime_error.
  RunswiftProcess(const std::vector<std::string>& argv, const std::string& logPath);
  ~RunswiftProcess();  // SIGKILL and reap if still running
  RunswiftProcess(const RunswiftProcess&) = delete;
  RunswiftProcess& operator=(const RunswiftProcess&) = delete;

  pid_t pid() const { return pid_; }
  void signal(int sig);
  bool running();  // reaps it if it has ended
  // Waits for the end at most timeoutMs; true if it ended.
  bool waitFor(int timeoutMs);
  // Exit code, or 128 + signal; -1 while running.
  int status() const { return status_; }
  const std::string& logPath() const { return logPath_; }
  std::string describeStatus() const;

 private:
  pid_t pid_ = -1;
  bool reaped_ = false;
  int status_ = -1;
  std::string logPath_;
};

}  // namespace sim
