#include "core/SystemCommandRunner.hpp"

#include <spawn.h>
#include <sys/wait.h>

#include <algorithm>

extern char** environ;

namespace libagent {

std::string commandLine(const SystemCommandConfig& c, const SystemRequest& r) {
  std::string line;
  switch (r.command) {
    case SystemCommand::StartRunswift: line = c.startRunswift; break;
    case SystemCommand::StopRunswift: line = c.stopRunswift; break;
    case SystemCommand::RestartNaoqi: line = c.restartNaoqi; break;
    case SystemCommand::RestartNetworking: line = c.restartNetworking; break;
    case SystemCommand::FlashChestBoard: line = c.flashChestBoard; break;
    case SystemCommand::Halt: line = c.halt; break;
    case SystemCommand::FlashAll: line = c.flashAll; break;
  }
  // Defence in depth behind Agent::stopRunswift(): "{pid}" is never filled with a pid <= 0
  // ("kill -1" signals every process we may signal, "kill 0" our own process group); such a
  // line is not run at all.
  if (line.find("{pid}") != std::string::npos && r.runswiftPid <= 0) return {};
  const std::string pid = std::to_string(r.runswiftPid);
  for (std::size_t at = line.find("{pid}"); at != std::string::npos; at = line.find("{pid}", at + pid.size()))
    line.replace(at, 5, pid);
  return line;
}

SystemCommandRunner::SystemCommandRunner(SystemCommandConfig config) : config_(std::move(config)) {}

SystemCommandRunner::~SystemCommandRunner() { reap(); }

void SystemCommandRunner::run(const SystemRequest& request) {
  reap();
  const std::string line = commandLine(config_, request);
  if (line.empty()) return;  // configured off
  std::string sh = "/bin/sh", dashC = "-c", cmd = line;
  char* argv[] = {sh.data(), dashC.data(), cmd.data(), nullptr};
  pid_t pid = 0;
  // posix_spawn uses vfork-like cloning: cheap even from a large NaoQi process.
  if (::posix_spawn(&pid, "/bin/sh", nullptr, nullptr, argv, environ) == 0) children_.push_back(pid);
}

std::size_t SystemCommandRunner::pending() {
  reap();
  return children_.size();
}

void SystemCommandRunner::reap() {
  children_.erase(std::remove_if(children_.begin(), children_.end(),
                                 [](pid_t p) {
                                   int status = 0;
                                   return ::waitpid(p, &status, WNOHANG) != 0;  // done or gone
                                 }),
                  children_.end());
}

}  // namespace libagent
