// A blocking loopback client of the Off-Nao stream (robot/transmitter/OffNaoProtocol.hpp:
// `length (u32 LE) + CBOR map` each way), for the tests that talk to the transmitter in-process
// and to the real runswift, and for offnao_probe. One copy for all three.
#pragma once

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <cstdint>
#include <string>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

#include "FreePort.hpp"
#include "transmitter/OffNaoProtocol.hpp"

namespace testsupport {

class OffNaoClient {
 public:
  using json = nlohmann::json;
  // Connects to 127.0.0.1:port, trying `attempts` times 50 ms apart (a robot process still
  // starting up), then reads with a timeout of `timeoutS`.
  explicit OffNaoClient(std::uint16_t port, int attempts = 1, int timeoutS = 3) {
    for (int i = 0; i < attempts && !connected_; ++i) {
      if (i > 0) std::this_thread::sleep_for(std::chrono::milliseconds(50));
      fd_ = ::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
      sockaddr_in a{};
      a.sin_family = AF_INET;
      a.sin_port = htons(port);
      a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
      connected_ = ::connect(fd_, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0;
      if (!connected_ && i + 1 < attempts) ::close(fd_);
    }
    timeval tv{timeoutS, 0};
    ::setsockopt(fd_, SOL_SOCKET, SO_RCVTIMEO, &tv, sizeof tv);
  }
  ~OffNaoClient() { ::close(fd_); }
  OffNaoClient(const OffNaoClient&) = delete;
  OffNaoClient& operator=(const OffNaoClient&) = delete;

  bool connected() const { return connected_; }
  // Sends bytes as they are; false if the socket took fewer.
  bool sendRaw(const std::vector<std::uint8_t>& b) {
    return ::send(fd_, b.data(), b.size(), MSG_NOSIGNAL) == static_cast<ssize_t>(b.size());
  }
  bool send(const json& j) { return sendRaw(offnao::frame(j)); }
  // The next payload as it came, undecoded (offnao_probe counts bytes): Got; None on a timeout
  // or a closed connection before its length; Cut when the connection ended inside it.
  enum class Payload { Got, None, Cut };
  Payload receivePayload(std::vector<std::uint8_t>& p) {
    std::uint8_t len[4];
    if (!readAll(len, 4)) return Payload::None;
    const std::uint32_t n = len[0] | len[1] << 8 | len[2] << 16 | static_cast<std::uint32_t>(len[3]) << 24;
    p.resize(n);
    return readAll(p.data(), n) ? Payload::Got : Payload::Cut;
  }
  // The next message; null on a timeout or when the robot closed the connection.
  json receive() {
    std::vector<std::uint8_t> p;
    if (receivePayload(p) != Payload::Got) return nullptr;
    return json::from_cbor(p);
  }
  // The next message of `type`, skipping stream records.
  json receiveType(const std::string& type) {
    for (int i = 0; i < 500; ++i) {
      json j = receive();
      if (j.is_null() || j.value("type", "") == type) return j;
    }
    return nullptr;
  }
  // True if the robot closed the connection (read returns 0) within the timeout.
  bool closedByPeer() {
    std::uint8_t b[4096];
    while (true) {
      const ssize_t n = ::recv(fd_, b, sizeof b, 0);
      if (n == 0) return true;
      if (n < 0) return false;
    }
  }

 private:
  bool readAll(std::uint8_t* p, std::size_t n) {
    while (n > 0) {
      const ssize_t k = ::recv(fd_, p, n, 0);
      if (k <= 0) return false;
      p += k;
      n -= static_cast<std::size_t>(k);
    }
    return true;
  }
  int fd_ = -1;
  bool connected_ = false;
};

}  // namespace testsupport
