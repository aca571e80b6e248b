// The Nao Receiver thread's module (§3.1.2, §3.4.2): receives team packets on transmitter.port
// and writes TeamData to the blackboard. tick() returns within ~100 ms.
#pragma once

#include <memory>

#include "blackboard/Section.hpp"
#include "receiver/TeamData.hpp"
#include "receiver/TeammateTracker.hpp"
#include "thread/Module.hpp"
#include "transmitter/TeamCommConfig.hpp"
#include "utils/Clock.hpp"

namespace net {
class UdpSocket;
}

namespace teamcomm {

class TeamReceiver : public Module {
 public:
  // Throws std::runtime_error if the port cannot be bound.
  // Packets are stamped on `clock` (utils/Clock.hpp) when they arrive; the wait for them is wall time.
  TeamReceiver(const TeamCommConfig& config, Section<TeamData>& out,
               const rstime::Clock& clock = rstime::monotonicClock());
  ~TeamReceiver() override;
  void tick() override;

 private:
  TeamCommConfig config_;
  Section<TeamData>& out_;
  const rstime::Clock& clock_;
  TeammateTracker tracker_;
  std::unique_ptr<net::UdpSocket> socket_;
};

}  // namespace teamcomm
