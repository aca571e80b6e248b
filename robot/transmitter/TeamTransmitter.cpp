#include "transmitter/TeamTransmitter.hpp"

#include <algorithm>

#include "transmitter/UdpSocket.hpp"
#include "utils/llog.hpp"

namespace teamcomm {
namespace {
constexpr rstime::Microseconds kMaxSleepUs = 100'000;
}  // namespace

std::uint32_t processUptimeMs(const rstime::Clock& clock) {
  static const rstime::Microseconds startUs = clock.nowUs();  // once per process
  return static_cast<std::uint32_t>(std::max<rstime::Microseconds>(0, clock.nowUs() - startUs) / 1000);
}

TeamPacket makePacket(const TeamCommConfig& c, const OwnState& own, bool penalised,
                      std::uint32_t sequence, std::uint32_t uptimeMs, rstime::Microseconds now) {
  TeamPacket p;
  p.team = c.teamNumber;
  p.player = c.playerNumber;
  p.flags = static_cast<std::uint8_t>((own.fallen ? kFlagFallen : 0) |
                                      (penalised ? kFlagPenalised : 0));
  p.sequence = sequence;
  p.uptimeMs = uptimeMs;
  const auto& pv = own.pose.var;  // row-major 3x3 of (x, y, theta)
  p.pose = {own.pose.x, own.pose.y, own.pose.theta};
  p.poseVar = {pv[0], pv[1], pv[2], pv[4], pv[5], pv[8]};
  const auto& bv = own.ballAbs.var;
  p.ball = {own.ballAbs.x, own.ballAbs.y};
  p.ballVar = {bv[0], bv[1], bv[4]};
  const auto& rv = own.ballRr.var;  // 2x2 of (distance, heading)
  p.ballRr = {own.ballRr.distance, own.ballRr.heading};
  p.ballRrVar = {rv[0], rv[1], rv[3]};
  if (own.ballSeenUs > 0) {
    const rstime::Microseconds ageMs = std::max<rstime::Microseconds>(0, now - own.ballSeenUs) / 1000;
    p.ballAgeMs = static_cast<std::uint32_t>(std::min<rstime::Microseconds>(ageMs, kBallNeverSeen - 1));
  }
  p.action = static_cast<std::uint8_t>(own.action);
  return p;
}

TeamTransmitter::TeamTransmitter(const TeamCommConfig& config, const Section<OwnState>& own,
                                 const Section<gc::GameInfo>* game, const rstime::Clock& clock)
    : config_(config), own_(own), game_(game), clock_(clock) {
  validate(config_);
  address_ = net::parseIPv4(config_.address, "transmitter.address");
  net::UdpSocket::Options o;
  o.port = 0;  // send from any port; the receiver binds transmitter.port
  o.fieldNetwork = config_.fieldNetwork;
  socket_ = std::make_unique<net::UdpSocket>(o);
  periodUs_ = static_cast<rstime::Microseconds>(1e6 / config_.rateHz);
  nextUs_ = clock_.nowUs();
}

TeamTransmitter::~TeamTransmitter() = default;

void TeamTransmitter::tick() {
  const rstime::Microseconds now = clock_.nowUs();
  if (now < nextUs_) {
    clock_.waitUntilUs(nextUs_, kMaxSleepUs);  // at most 100 ms of wall time: a stop is seen
    return;
  }
  // Absolute deadlines keep the 5 Hz from drifting; after a long stall, skip rather than burst.
  nextUs_ += periodUs_;
  if (nextUs_ < now) nextUs_ = now + periodUs_;
  const bool penalised = game_ && game_->read().penalised;
  const TeamPacket p =
      makePacket(config_, own_.read(), penalised, sequence_, processUptimeMs(clock_), clock_.nowUs());
  ++sequence_;
  const auto bytes = encode(p);
  if (!socket_->sendTo(bytes, address_, config_.port)) {
    // Expected before the Wi-Fi is up; log the first and then every 100th.
    if (sendErrors_++ % 100 == 0) llog(WARNING) << "team packet: " << socket_->error();
  }
}

}  // namespace teamcomm
