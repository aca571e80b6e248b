// The team receiver's logic without sockets (§3.4.2), driven by the receiver module and by the
// tests with their own clock. A hostile network loses, duplicates, reorders and delays packets;
// every packet is either taken or dropped with a counted reason:
//  - malformed or truncated (decode), our own broadcast coming back, another team's, a player
//    number our team does not have;
//  - Duplicate / Old: each sender's packets are ordered by its uptime (which, unlike the
//    sequence number, survives a restart of its transmitter module); only a newer one is taken;
//  - Late: the robots' clocks are not synchronised, so the tracker keeps, per sender, the
//    smallest (arrival - uptime) seen, i.e. the fastest path, and reads the extra delay of each
//    packet against it. A packet whose data is already older than receiver.timeout is dropped.
// A team-mate not heard for receiver.timeout ages out (present = false). Its clock estimate is
// kept, so a stray packet delayed past the timeout is still recognised as late; three late
// packets in a row from an absent team-mate mean it restarted (uptime back near 0) and reset it.
#pragma once

#include <span>

#include "receiver/TeamData.hpp"
#include "transmitter/TeamCommConfig.hpp"

namespace teamcomm {

class TeammateTracker {
 public:
  explicit TeammateTracker(const TeamCommConfig& config);

  std::optional<Rejection> onDatagram(std::span<const std::uint8_t> bytes, rstime::Microseconds now);
  // Marks team-mates not heard for receiver.timeout as absent.
  void age(rstime::Microseconds now);
  const TeamData& data() const { return data_; }

 private:
  struct Clock {
    bool valid = false;
    rstime::Microseconds minOffsetUs = 0;  // min over packets of (arrival - uptime)
    rstime::Microseconds updatedUs = 0;
    int lateRun = 0;
    std::uint32_t lastLateUptimeMs = 0;
  };
  std::optional<Rejection> judge(const TeamPacket& p, rstime::Microseconds now);

  TeamCommConfig config_;
  TeamData data_;
  std::array<Clock, kMaxPlayer + 1> clocks_{};
};

}  // namespace teamcomm
