// System commands started by chest-button gestures (§3.1.1, digest §1.3.2). They all go through
// this one interface so that tests, the DCM host and the simulator observe them instead of
// restarting the machine. SystemCommandRunner is the implementation a robot uses.
#pragma once

#include <sys/types.h>

#include <string_view>

namespace libagent {

enum class SystemCommand {
  StartRunswift,      // 3 clicks, no runswift attached
  StopRunswift,       // 3 clicks, a runswift attached (request.runswiftPid)
  RestartNaoqi,       // 3 clicks + foot bumper: run level a (image/etc/inittab, Fig 3.1)
  RestartNetworking,  // 4 clicks: networking and Avahi
  FlashChestBoard,    // 4 clicks + foot bumper: run level c
  Halt,               // chest held > 3 s
  FlashAll,           // chest held > 3 s + foot bumper: run level b
};
std::string_view name(SystemCommand c);

struct SystemRequest {
  SystemCommand command;
  pid_t runswiftPid = 0;  // the attached runswift, for StopRunswift
};

class CommandRunner {
 public:
  virtual ~CommandRunner() = default;
  // Called from the DCM thread: must return at once (start the command, never wait for it).
  virtual void run(const SystemRequest& request) = 0;
};

}  // namespace libagent
