// The Nao Transmitter thread's module (§3.1.2, §3.4.2): broadcasts our pose, ball and action
// to the team at transmitter.rate (5 Hz). tick() sleeps at most ~100 ms.
#pragma once

#include <cstdint>
#include <memory>

#include "blackboard/Section.hpp"
#include "gamecontroller/GameInfo.hpp"
#include "thread/Module.hpp"
#include "transmitter/OwnState.hpp"
#include "transmitter/TeamCommConfig.hpp"
#include "transmitter/TeamPacket.hpp"
#include "utils/Clock.hpp"

namespace net {
class UdpSocket;
}

namespace teamcomm {

// Milliseconds on `clock` since this process first asked (the packet's uptime, which orders a
// sender's packets across restarts of its transmitter module). On the injected clock, like the
// receivers' arrival stamps, so a simulation at 20x real time does not look like late packets.
std::uint32_t processUptimeMs(const rstime::Clock& clock);

// The packet describing `own` at time `now` (pure; the tests and tools build packets with it).
TeamPacket makePacket(const TeamCommConfig& c, const OwnState& own, bool penalised,
                      std::uint32_t sequence, std::uint32_t uptimeMs, rstime::Microseconds now);

class TeamTransmitter : public Module {
 public:
  // game may be null (the penalised flag is then never set).
  // `clock` (utils/Clock.hpp): the 5 Hz, the uptime and the ball's age are on it.
  TeamTransmitter(const TeamCommConfig& config, const Section<OwnState>& own,
                  const Section<gc::GameInfo>* game, const rstime::Clock& clock = rstime::monotonicClock());
  ~TeamTransmitter() override;
  void tick() override;

  std::uint32_t sent() const { return sequence_; }
  std::uint64_t sendErrors() const { return sendErrors_; }

 private:
  TeamCommConfig config_;
  const Section<OwnState>& own_;
  const Section<gc::GameInfo>* game_;
  const rstime::Clock& clock_;
  std::unique_ptr<net::UdpSocket> socket_;
  std::uint32_t address_ = 0;
  rstime::Microseconds periodUs_;
  rstime::Microseconds nextUs_;
  std::uint32_t sequence_ = 0;
  std::uint64_t sendErrors_ = 0;
};

}  // namespace teamcomm
