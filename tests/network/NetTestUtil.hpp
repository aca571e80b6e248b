// Helpers for the loopback network tests: ports the kernel hands out (tests run concurrently, so
// no fixed port numbers), and waiting for a condition with a deadline.
#pragma once

#include <chrono>
#include <cstdint>
#include <functional>
#include <thread>

#include "transmitter/UdpSocket.hpp"
#include "utils/time.hpp"

namespace nettest {

inline constexpr std::uint32_t kLoopback = 0x7F000001;  // 127.0.0.1

// A UDP port that was free a moment ago (bound to port 0, then released).
inline std::uint16_t freeUdpPort() {
  net::UdpSocket::Options o;
  o.bindAddress = "127.0.0.1";
  o.port = 0;
  o.reuseAddress = false;
  net::UdpSocket s(o);
  return s.localPort();
}

// Polls `done` every 5 ms until it holds or `timeoutMs` passes; returns whether it held.
inline bool waitFor(const std::function<bool()>& done, int timeoutMs) {
  const rstime::Microseconds end = rstime::nowUs() + static_cast<rstime::Microseconds>(timeoutMs) * 1000;
  while (rstime::nowUs() < end) {
    if (done()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return done();
}

}  // namespace nettest
