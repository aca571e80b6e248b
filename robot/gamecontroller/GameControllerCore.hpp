// The GameController logic without sockets (§3.4.1, §6.13), driven by the receiver module and
// directly by the tests with their own clock:
//  - validates every datagram (length, header, version, values, our team) and counts drops;
//  - latches on to the first GameController that sends a valid packet for our team, counts and
//    warns once about any other address, and releases the latch after gamecontroller.timeout
//    of silence (the GameController is then "lost": its last state is kept, because stopping
//    the robots of a running game for a Wi-Fi hiccup would cost more than playing on);
//  - before any GameController is heard, reports the configured fallback game;
//  - turns chest-button clicks into a manual penalise/unpenalise: with a v7 GameController a
//    "RGrt" v1 request, repeated with each return packet until the GameController's packets
//    confirm it or gamecontroller.manualhold runs out; meanwhile GameInfo says "waiting for the
//    GameController" (manualRequestPending) and penalised stays what the GameController says,
//    which is spoken when it changes. Without a GameController the SPL button interface (a
//    click penalises; the next unpenalises into PLAYING); with a v18 GameController nothing, as
//    v18 has no manual message and the GameController decides;
//  - while a GameController is heard, sends return packets at gamecontroller.statusrate (2 Hz):
//    v7 ALIVE, as the GameController's own robot library does, and v18 status ("RGrt" v4).
//    Issue 21: the 2013 GameController acts on a robot's message only when it differs from the
//    last one it had from that slot, and that starts at 0 = MAN_PENALISE; the ALIVEs in between
//    make every request a change, and keep the robot shown online;
//  - v7: when the packet's two goal colours are equal it does not say which goal is ours; the
//    configured one (gamecontroller.ourgoal, swapped in the second half) is used.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "gamecontroller/GameControllerConfig.hpp"
#include "gamecontroller/GameInfo.hpp"
#include "transmitter/OwnState.hpp"
#include "utils/time.hpp"

namespace gc {

struct Outgoing {
  std::vector<std::uint8_t> bytes;
  std::uint32_t address = 0;  // IPv4 host order
  std::uint16_t port = 0;
};

struct Event {
  enum Kind {
    StateChanged,         // text is what to say ("playing", "penalised")
    GameControllerHeard,  // latched on to a GameController
    GameControllerLost,
    OtherGameController,  // a second GameController sent (reported once per address)
    ManualRequest,        // chest button: a penalise/unpenalise request sent
    ManualUnconfirmed,    // the GameController did not confirm the request in time
    ButtonInterface,      // chest button without a GameController: local state changed
    ButtonIgnored,        // chest button while a v18 GameController decides
  };
  Kind kind;
  std::string text;
};

class GameControllerCore {
 public:
  explicit GameControllerCore(const GameControllerConfig& config);

  // A datagram from `fromAddress` (host-order IPv4). Returns why it was dropped, if it was.
  std::optional<Rejection> onDatagram(std::span<const std::uint8_t> bytes,
                                      std::uint32_t fromAddress, rstime::Microseconds now);
  // A chest-button penalise/unpenalise gesture. Returns the packet to send, if any.
  std::optional<Outgoing> onChestClick(rstime::Microseconds now);
  // Time passes: GameController loss, manual-request expiry, the return packet if due.
  std::optional<Outgoing> onTick(rstime::Microseconds now, const OwnState* own);
  void noteReturnSent();

  const GameInfo& info() const { return info_; }
  bool live() const { return latched_.has_value(); }
  // Events since the last call, oldest first.
  std::vector<Event> takeEvents();

 private:
  void recompute(rstime::Microseconds now);
  Outgoing v7Return(std::uint32_t message) const;
  void emit(Event::Kind k, std::string text);

  GameControllerConfig config_;
  GameInfo local_;                 // fallback game, button interface, last state after a loss
  std::optional<GameInfo> gc_;     // the latched GameController's latest view
  std::optional<std::uint32_t> latched_;
  rstime::Microseconds lastPacketUs_ = 0;
  struct Pending {
    bool penalise;
    rstime::Microseconds untilUs;
  };
  std::optional<Pending> pending_;
  rstime::Microseconds nextReturnUs_ = 0;
  std::vector<std::uint32_t> warnedAddresses_;
  std::uint64_t accepted_ = 0;
  std::array<std::uint64_t, kRejectionCount> dropped_{};
  std::uint64_t returnsSent_ = 0;
  GameInfo info_;
  std::vector<Event> events_;
};

}  // namespace gc
