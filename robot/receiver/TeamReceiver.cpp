#include "receiver/TeamReceiver.hpp"

#include "transmitter/UdpSocket.hpp"
#include "utils/llog.hpp"

namespace teamcomm {
namespace {
constexpr rstime::Microseconds kTickUs = 100'000;
}

TeamReceiver::TeamReceiver(const TeamCommConfig& config, Section<TeamData>& out, const rstime::Clock& clock)
    : config_(config), out_(out), clock_(clock), tracker_(config) {
  validate(config_);
  net::UdpSocket::Options o;
  o.bindAddress = config_.bindAddress;
  o.port = config_.port;
  socket_ = std::make_unique<net::UdpSocket>(o);
}

TeamReceiver::~TeamReceiver() = default;

void TeamReceiver::tick() {
  const rstime::Microseconds end = rstime::nowUs() + kTickUs;
  for (rstime::Microseconds now = rstime::nowUs(); now < end; now = rstime::nowUs()) {
    auto d = socket_->receive(end - now);
    if (!d) break;
    if (auto why = tracker_.onDatagram(d->bytes, clock_.nowUs())) {
      llog(DEBUG2) << "team packet from " << net::formatIPv4(d->fromAddress) << " dropped: "
                   << name(*why);
    }
  }
  tracker_.age(clock_.nowUs());
  out_.write(tracker_.data());
}

}  // namespace teamcomm
