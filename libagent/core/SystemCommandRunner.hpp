// The CommandRunner of a real robot: each SystemCommand is a shell command line, started with
// posix_spawn("/bin/sh -c ...") so the DCM thread never waits for it (the 2010 code used C's
// system(), §3.1.1, which blocks). Commands that must outlive NaoQi (restarting it, flashing
// boards) go through the custom run-once init levels of image/etc/inittab (Fig 3.1), whose
// parent is init, not NaoQi.
#pragma once

#include <sys/types.h>

#include <string>
#include <vector>

#include "core/CommandRunner.hpp"
#include "core/ProgramOptionsFwd.hpp"

namespace libagent {

struct SystemCommandConfig {
  // "{pid}" is replaced by the attached runswift's pid.
  std::string startRunswift = "setsid /home/nao/bin/runswift >/dev/null 2>&1 </dev/null &";
  std::string stopRunswift = "kill {pid}";
  std::string restartNaoqi = "/sbin/init a";   // nr:a:once:/etc/init.d/naoqi restart
  std::string restartNetworking = "/etc/init.d/networking restart; /etc/init.d/avahi-daemon restart";
  std::string flashChestBoard = "/sbin/init c";  // fc:c:once:/home/nao/bin/flash-chestboard-wrapper
  std::string halt = "/sbin/halt";
  std::string flashAll = "/sbin/init b";  // fa:b:once:/home/nao/bin/flash-all
};

// Keys "agent.command.*" (start_runswift, stop_runswift, restart_naoqi, restart_networking,
// flash_chestboard, halt, flash_all); an empty value disables that gesture's command.
void addSystemCommandOptions(boost::program_options::options_description& desc);
SystemCommandConfig systemCommandConfig(const boost::program_options::variables_map& vm);

// The shell line for a request ("{pid}" substituted); empty (not run) when the line has a
// "{pid}" and the request's pid is not positive.
std::string commandLine(const SystemCommandConfig& config, const SystemRequest& request);

class SystemCommandRunner final : public CommandRunner {
 public:
  explicit SystemCommandRunner(SystemCommandConfig config = {});
  ~SystemCommandRunner() override;  // reaps finished children; never waits for running ones
  void run(const SystemRequest& request) override;

  // Children not yet reaped (they finished or not); reaps finished ones first.
  std::size_t pending();

 private:
  void reap();
  SystemCommandConfig config_;
  std::vector<pid_t> children_;
};

}  // namespace libagent
