// A loopback port that was free a moment ago (bound to port 0 on 127.0.0.1, the kernel's choice,
// then released), so that tests running side by side do not hear each other. One copy for the
// tests that have no UdpSocket (tests/network/NetTestUtil.hpp's freeUdpPort uses the robot's).
#pragma once

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cstdint>

namespace testsupport {

// type: SOCK_STREAM (TCP) or SOCK_DGRAM (UDP).
inline std::uint16_t freeLoopbackPort(int type) {
  const int fd = ::socket(AF_INET, type | SOCK_CLOEXEC, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  ::bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof a);
  socklen_t n = sizeof a;
  ::getsockname(fd, reinterpret_cast<sockaddr*>(&a), &n);
  ::close(fd);
  return ntohs(a.sin_port);
}

inline std::uint16_t freeTcpPort() { return freeLoopbackPort(SOCK_STREAM); }
inline std::uint16_t freeUdpPort() { return freeLoopbackPort(SOCK_DGRAM); }

}  // namespace testsupport
