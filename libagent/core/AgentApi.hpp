// The Agent as a host sees it: the DCM test host, the simulator and the NaoQi glue all drive an
// Agent through this interface, whether they link it or load libagent.so with dlopen()
// (core/AgentEntry.hpp). Header-only, so a host that dlopen()s needs no symbol from the library.
#pragma once

#include <functional>
#include <string_view>

#include "core/AgentStatus.hpp"
#include "block/BlockClock.hpp"

namespace libagent {

// Says a short sentence aloud (§3.2.3); must not block (on a robot: NaoQi's text-to-speech
// behind core/AsyncLineSink.hpp).
using Speaker = std::function<void(std::string_view text)>;

enum class LogLevel { Error, Warning, Info };
// Where an Agent's log lines go; must not block. Empty: stderr.
using Logger = std::function<void(LogLevel level, std::string_view line)>;

class AgentApi {
 public:
  virtual ~AgentApi() = default;
  // Before each DCM cycle: takes runswift's newest commands (or the safety behaviour's) and
  // writes them to the DCM. Never throws.
  virtual void preCycle() noexcept = 0;
  // After each DCM cycle: reads every sensor, handles buttons and warnings, publishes the frame
  // and posts the semaphore. Never throws.
  virtual void postCycle() noexcept = 0;
  // For lockstep hosts (the simulator): waits until runswift has published a command not yet
  // taken, at most timeoutUs of wall time. True if one is there.
  virtual bool waitForCommands(agentblock::Microseconds timeoutUs) noexcept = 0;
  virtual AgentStatus status() const noexcept = 0;
};

}  // namespace libagent
