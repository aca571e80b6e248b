// What the team-mates said (§3.4.2: "incorporated at the Localisation level", the team ball of
// §5.6.3): the blackboard section the team receiver writes. Indexed by player number.
#pragma once

#include <array>
#include <cstdint>

#include "transmitter/TeamPacket.hpp"
#include "utils/time.hpp"

namespace teamcomm {

struct Teammate {
  bool present = false;   // heard within receiver.timeout (data fresh enough to use)
  TeamPacket packet{};    // the newest accepted packet
  rstime::Microseconds receivedUs = 0;  // when it arrived (our clock)
  // When it was sent, on our clock: arrival minus the extra delay it had over the fastest
  // packet seen from that player (clocks are not synchronised; see TeammateTracker).
  rstime::Microseconds sentUs = 0;
  std::uint64_t accepted = 0;
  std::uint64_t lost = 0;        // gaps in the sequence numbers
  std::uint64_t duplicates = 0;
  std::uint64_t old = 0;         // arrived after a newer one (reordered)
  std::uint64_t late = 0;        // arrived too late to be of use

  // How old the data is at `now`, and how long ago the team-mate saw the ball (-1: never).
  rstime::Microseconds ageUs(rstime::Microseconds now) const { return now - sentUs; }
  rstime::Microseconds ballAgeUs(rstime::Microseconds now) const {
    if (packet.ballAgeMs == kBallNeverSeen) return -1;
    return static_cast<rstime::Microseconds>(packet.ballAgeMs) * 1000 + ageUs(now);
  }
};

struct TeamData {
  std::array<Teammate, kMaxPlayer + 1> mates{};  // [player number]; [0] unused
  std::uint64_t accepted = 0;
  std::array<std::uint64_t, kRejectionCount> dropped{};

  std::uint64_t droppedCount(Rejection r) const { return dropped[static_cast<std::size_t>(r)]; }
};

}  // namespace teamcomm
