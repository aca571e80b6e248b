// The Nao Receiver thread's module (§3.1.2, §3.4.2): receives team packets on transmitter.port
// and writes TeamData to the blackboard. tick() returns within ~100 ms.
#pragma once

#include <memory>

#include "blackboard/Section.hpp"
#include "receiver/TeamData.hpp"
#include "receiver/TeammateTracker.hpp"
#include "thread/Module.hpp"
#include "transmitter/TeamCommConfig.hpp"

namespace net {
class UdpSocket;
}

namespace teamcomm {

class TeamReceiver : public Module {
 public:
  // Throws std::runtime_error if the port cannot be bound.
  TeamReceiver(const TeamCommConfig& config, Section<TeamData>& out);
  ~TeamReceiver() override;
  void tick() override;

 private:
  TeamCommConfig config_;
  Section<TeamData>& out_;
  TeammateTracker tracker_;
  std::unique_ptr<net::UdpSocket> socket_;
};

}  // namespace teamcomm
