// A runswift process the simulator started (fork/exec), its output in a log file. It dies with
// the simulator (PR_SET_PDEATHSIG: SIGKILL), so a crashed or killed simulator leaves no runswift
// behind. Linux sends that signal when the *thread* that forked ends: create it from a thread
// that outlives it (the simulator's main thread).
#pragma once

#include <sys/types.h>

#include <string>
#include <vector>

namespace sim {

// A robot's `runswift = button` start (issue 19, §3.1.1): the shell line libagent's
// SystemCommandRunner runs on three chest clicks, as the robot's libagent.cfg names
// /home/nao/bin/start-runswift; here the checkout's image script with the simulator's binary,
// this robot's arguments, its pid file and its output in the robot's run folder. Detached
// (setsid ... &) as on the robot, so the runswift is not the simulator's child: the simulator
// finds it by libagent's status and stops it by pid.
// `s` quoted for /bin/sh: 'it'\''s'.
inline std::string shellQuote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

inline std::string buttonStartLine(const std::string& script, const std::vector<std::string>& argv,
                                   const std::string& pidFile, const std::string& logPath) {
  std::string line = "RUNSWIFT=" + shellQuote(argv.at(0)) + " RUNSWIFT_PIDFILE=" + shellQuote(pidFile) +
                     " RUNSWIFT_LOG=" + shellQuote(logPath) + " setsid " + shellQuote(script);
  for (std::size_t i = 1; i < argv.size(); ++i) line += " " + shellQuote(argv[i]);
  // The script's own messages ("already running", "no runswift at ...") beside the log.
  return line + " >/dev/null 2>>" + shellQuote(logPath + ".start") + " </dev/null &";
}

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
