#include "RunswiftProcess.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

#include "utils/time.hpp"

namespace sim {

RunswiftProcess::RunswiftProcess(const std::vector<std::string>& argv, const std::string& logPath)
    : logPath_(logPath) {
  if (argv.empty()) throw std::invalid_argument("runswift: empty command line");
  if (::access(argv[0].c_str(), X_OK) != 0)
    throw std::runtime_error("cannot run runswift '" + argv[0] + "': " + std::strerror(errno) +
                             " (build it, or pass --runswift PATH)");
  const int log = ::open(logPath.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (log < 0) throw std::runtime_error("cannot write runswift's log '" + logPath + "': " + std::strerror(errno));
  std::vector<std::string> copy = argv;
  std::vector<char*> args;
  for (auto& a : copy) args.push_back(a.data());
  args.push_back(nullptr);
  const pid_t parent = ::getpid();
  pid_ = ::fork();
  if (pid_ < 0) {
    ::close(log);
    throw std::runtime_error(std::string("fork: ") + std::strerror(errno));
  }
  if (pid_ == 0) {
    // The child: only async-signal-safe calls until exec.
    // SIGKILL, not SIGTERM: a runswift whose libagent is gone would wait agent.timeout_ms for
    // frames before it could end. Note: the "parent" is the thread that forked.
    ::prctl(PR_SET_PDEATHSIG, SIGKILL);
    if (::getppid() != parent) ::_exit(126);  // the simulator died before prctl
    ::dup2(log, 1);
    ::dup2(log, 2);
    sigset_t none;
    sigemptyset(&none);
    ::sigprocmask(SIG_SETMASK, &none, nullptr);
    ::execv(args[0], args.data());
    const char msg[] = "simulator: cannot exec runswift\n";
    [[maybe_unused]] auto n = ::write(2, msg, sizeof msg - 1);
    ::_exit(127);
  }
  ::close(log);
}

RunswiftProcess::~RunswiftProcess() {
  if (running()) {
    ::kill(pid_, SIGKILL);
    waitFor(5000);
  }
}

void RunswiftProcess::signal(int sig) {
  if (!reaped_) ::kill(pid_, sig);
}

bool RunswiftProcess::running() {
  if (reaped_) return false;
  int st = 0;
  const pid_t r = ::waitpid(pid_, &st, WNOHANG);
  if (r == 0) return true;
  reaped_ = true;
  status_ = r < 0 ? 255 : WIFEXITED(st) ? WEXITSTATUS(st) : 128 + WTERMSIG(st);
  return false;
}

bool RunswiftProcess::waitFor(int timeoutMs) {
  const rstime::Microseconds end = rstime::nowUs() + rstime::Microseconds{timeoutMs} * 1000;
  while (running()) {
    if (rstime::nowUs() >= end) return false;
    rstime::sleepForUs(2000);
  }
  return true;
}

std::string RunswiftProcess::describeStatus() const {
  if (!reaped_) return "running";
  if (status_ > 128) {
    const char* s = ::strsignal(status_ - 128);
    return std::string("killed by ") + (s ? s : "signal " + std::to_string(status_ - 128));
  }
  return "exit code " + std::to_string(status_);
}

}  // namespace sim
