// A UDP endpoint on boost::asio (§3.1.2: the network threads use Boost::Asio) for the
// GameController receiver and the team transmitter/receiver. Every wait has a timeout so a
// module's tick() returns within ~100 ms and shutdown is prompt; send errors (no Wi-Fi yet,
// network unreachable) are reported, never thrown, because a robot must keep playing when the
// network flaps. Bad addresses and ports that cannot be bound are configuration errors: they
// throw std::runtime_error naming the address.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "utils/time.hpp"

namespace net {

struct Datagram {
  std::vector<std::uint8_t> bytes;
  std::uint32_t fromAddress = 0;  // IPv4, host order
  std::uint16_t fromPort = 0;
  rstime::Microseconds receivedUs = 0;
};

// 127.0.0.0/8: the only destinations a socket without fieldNetwork may send to.
constexpr bool isLoopback(std::uint32_t address) { return (address >> 24) == 127; }

// "a.b.c.d" -> host-order IPv4; throws std::invalid_argument naming `what` when malformed.
std::uint32_t parseIPv4(const std::string& text, const std::string& what);
std::string formatIPv4(std::uint32_t address);

class UdpSocket {
 public:
  struct Options {
    std::string bindAddress = "0.0.0.0";
    std::uint16_t port = 0;  // 0: any free port (a sender)
    bool reuseAddress = true;  // several processes (simulated robots) share a port
    bool broadcast = true;     // allowed to send to a broadcast address
    // Off (the default everywhere but on the field): sendTo() refuses every destination
    // outside 127.0.0.0/8, so nothing started from a checkout, by the simulator, a test or a
    // tool can put a packet on the machine's real network. On: network.field=true, which only
    // the robot's field.cfg sets (image/home/nao/data/field.cfg).
    bool fieldNetwork = false;
  };
  explicit UdpSocket(const Options& options);
  ~UdpSocket();
  UdpSocket(const UdpSocket&) = delete;
  UdpSocket& operator=(const UdpSocket&) = delete;

  // Waits at most timeoutUs for one datagram (larger ones than 64 KiB cannot exist in UDP);
  // timeoutUs <= 0 takes one that has already arrived, without waiting.
  std::optional<Datagram> receive(rstime::Microseconds timeoutUs);
  // True if the datagram was handed to the kernel; on failure `error()` says why. A
  // destination outside loopback without Options::fieldNetwork is refused (never sent).
  bool sendTo(std::span<const std::uint8_t> bytes, std::uint32_t address, std::uint16_t port);
  const std::string& error() const { return error_; }

  std::uint16_t localPort() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  bool fieldNetwork_ = false;
  std::string error_;
};

}  // namespace net
