#include "transmitter/UdpSocket.hpp"

#include <algorithm>
#include <array>
#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/udp.hpp>
#include <chrono>
#include <stdexcept>

namespace net {

namespace asio = boost::asio;
using asio::ip::udp;

std::uint32_t parseIPv4(const std::string& text, const std::string& what) {
  boost::system::error_code ec;
  const auto a = asio::ip::make_address_v4(text, ec);
  if (ec) throw std::invalid_argument(what + ": '" + text + "' is not an IPv4 address (a.b.c.d)");
  return a.to_uint();
}

std::string formatIPv4(std::uint32_t address) { return asio::ip::address_v4(address).to_string(); }

struct UdpSocket::Impl {
  asio::io_context io;
  udp::socket socket{io};
  std::array<std::uint8_t, 65536> buffer{};
  udp::endpoint from;
  bool pending = false;                 // an async receive is outstanding
  std::optional<Datagram> ready;        // filled by the completion handler
  boost::system::error_code lastError;
};

UdpSocket::UdpSocket(const Options& o) : impl_(std::make_unique<Impl>()), fieldNetwork_(o.fieldNetwork) {
  const std::string where = o.bindAddress + ":" + std::to_string(o.port);
  const auto address = asio::ip::address_v4(parseIPv4(o.bindAddress, "bind address"));
  boost::system::error_code ec;
  impl_->socket.open(udp::v4(), ec);
  if (ec) throw std::runtime_error("cannot open a UDP socket: " + ec.message());
  if (o.reuseAddress) impl_->socket.set_option(udp::socket::reuse_address(true), ec);
  if (o.broadcast) impl_->socket.set_option(asio::socket_base::broadcast(true), ec);
  impl_->socket.bind(udp::endpoint(address, o.port), ec);
  if (ec) throw std::runtime_error("cannot bind UDP " + where + ": " + ec.message());
}

UdpSocket::~UdpSocket() {
  boost::system::error_code ec;
  impl_->socket.close(ec);
}

std::optional<Datagram> UdpSocket::receive(rstime::Microseconds timeoutUs) {
  Impl& m = *impl_;
  if (!m.pending) {
    m.pending = true;
    m.socket.async_receive_from(asio::buffer(m.buffer), m.from,
                                [&m](const boost::system::error_code& ec, std::size_t n) {
                                  m.pending = false;
                                  if (ec) {
                                    m.lastError = ec;
                                    return;
                                  }
                                  Datagram d;
                                  d.bytes.assign(m.buffer.begin(), m.buffer.begin() +
                                                                       static_cast<long>(n));
                                  d.fromAddress = m.from.address().to_v4().to_uint();
                                  d.fromPort = m.from.port();
                                  d.receivedUs = rstime::nowUs();
                                  m.ready = std::move(d);
                                });
  }
  if (m.io.stopped()) m.io.restart();
  const rstime::Microseconds deadline = rstime::nowUs() + std::max<rstime::Microseconds>(timeoutUs, 0);
  // The outstanding receive stays queued across calls, so no datagram is lost between ticks.
  // A zero timeout polls: run_one_for(0) would return before looking at the socket at all.
  if (timeoutUs <= 0) m.io.poll_one();
  else m.io.run_one_for(std::chrono::microseconds(timeoutUs));
  std::optional<Datagram> out = std::move(m.ready);
  m.ready.reset();
  if (m.lastError) {
    error_ = m.lastError.message();
    m.lastError = {};
    // A failing socket completes at once; wait out the timeout so callers never spin.
    rstime::sleepUntilUs(deadline);
  }
  return out;
}

bool UdpSocket::sendTo(std::span<const std::uint8_t> bytes, std::uint32_t address,
                       std::uint16_t port) {
  if (!fieldNetwork_ && !isLoopback(address)) {
    error_ = "send to " + formatIPv4(address) + ":" + std::to_string(port) +
             " refused: not a loopback address and network.field is off";
    return false;
  }
  boost::system::error_code ec;
  impl_->socket.send_to(asio::buffer(bytes.data(), bytes.size()),
                        udp::endpoint(asio::ip::address_v4(address), port), 0, ec);
  if (ec) {
    error_ = "send to " + formatIPv4(address) + ":" + std::to_string(port) + ": " + ec.message();
    return false;
  }
  return true;
}

std::uint16_t UdpSocket::localPort() const {
  boost::system::error_code ec;
  return impl_->socket.local_endpoint(ec).port();
}

}  // namespace net
