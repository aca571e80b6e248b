// The project's own GameController (issue 8): plays a game script, broadcasting the game as
// RoboCupGameControlData of the chosen version at 2 Hz (and at once after every change), and
// answers return packets as that version's GameController does (v7: manual penalise and
// unpenalise; v18: status packets are logged). Simulated matches and the tests run it.
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <mutex>
#include <string>

#include "GameModel.hpp"
#include "GameScript.hpp"

namespace gcsim {

struct SenderOptions {
  int version = 7;
  std::string address = "127.255.255.255";  // where the packets go: every process on this host
  std::uint16_t port = 3838;
  std::uint16_t returnPort = 0;             // 0: 3838 for v7, 3939 for v18
  std::string bindAddress = "0.0.0.0";      // the address the packets come from
  bool fieldNetwork = false;                // may send beyond 127.0.0.0/8 (--field-network)
  double rateHz = 2.0;
  bool stopAtEnd = true;                    // stop after the script's 'end'
  bool bothGoalsYellow = false;             // v7 goal colours as the 2013 GameController's defaults
};

class GameControllerSender {
 public:
  // log receives one JSON line per script command applied and per return packet.
  GameControllerSender(const SenderOptions& options, GameScript script,
                       std::function<void(const std::string&)> log = {});

  // Runs until `stop` is set, or the script's 'end' when stopAtEnd.
  // Throws std::runtime_error if the return port cannot be bound.
  void run(const std::atomic<bool>& stop);

  GameModel game() const;  // a snapshot (the tests look at it)
  std::uint64_t packetsSent() const { return sent_.load(); }
  std::uint64_t returnsReceived() const { return returns_.load(); }

 private:
  SenderOptions options_;
  GameScript script_;
  std::function<void(const std::string&)> log_;
  mutable std::mutex mutex_;
  GameModel game_;
  std::atomic<std::uint64_t> sent_{0}, returns_{0};
};

}  // namespace gcsim
