// The GameController receiver thread's module (§3.1.2, §3.4.1): a thin shell around
// GameControllerCore that owns the UDP socket, polls the chest button, speaks state changes
// and writes GameInfo to the blackboard. tick() returns within ~100 ms.
#pragma once

#include <memory>

#include "blackboard/Section.hpp"
#include "gamecontroller/GameControllerConfig.hpp"
#include "gamecontroller/GameControllerCore.hpp"
#include "gamecontroller/GameInfo.hpp"
#include "thread/Module.hpp"
#include "transmitter/OwnState.hpp"
#include "types/ButtonPresses.hpp"
#include "utils/Clock.hpp"

namespace net {
class UdpSocket;
}

namespace gc {

class GameControllerReceiver : public Module {
 public:
  // buttons and own may be null (no chest button; no pose for v18 status packets).
  // Throws std::runtime_error if the port cannot be bound.
  // The core's times (packet arrivals, its timeouts, the return packets' rate and ball age) are
  // on `clock` (utils/Clock.hpp): the simulator's GameController runs on simulated time.
  GameControllerReceiver(const GameControllerConfig& config, Section<GameInfo>& out,
                         const Section<ButtonPresses>* buttons, const Section<OwnState>* own,
                         const rstime::Clock& clock = rstime::monotonicClock());
  ~GameControllerReceiver() override;

  void tick() override;

  // The port actually bound (0 when not connected).
  std::uint16_t localPort() const;

 private:
  void pollButtons(rstime::Microseconds now);
  void send(const Outgoing& o);
  void report();

  GameControllerConfig config_;
  Section<GameInfo>& out_;
  const Section<ButtonPresses>* buttons_;
  const Section<OwnState>* own_;
  const rstime::Clock& clock_;
  GameControllerCore core_;
  std::unique_ptr<net::UdpSocket> socket_;  // null when gamecontroller.connect=false
  std::uint32_t lastGestures_ = 0;
};

}  // namespace gc
