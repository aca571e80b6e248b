// libFuzzer target: the team packet parser and the team receiver's bookkeeping.
// The input is cut into datagrams (a 1-byte length before each); they are fed to a
// TeammateTracker 70 ms apart. Properties: no crash; an accepted packet re-encodes to the same
// bytes; counters add up (every datagram is accepted or dropped with one reason).
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <numeric>
#include <span>
#include <vector>

#include "FuzzCheck.hpp"
#include "receiver/TeammateTracker.hpp"
#include "transmitter/TeamPacket.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::span<const std::uint8_t> in(data, size);
  if (auto p = teamcomm::decode(in)) {
    const auto again = teamcomm::encode(*p);
    FUZZ_CHECK(again.size() == size);
    auto back = teamcomm::decode(again);
    FUZZ_CHECK(back.ok() && *back == *p);
  }

  teamcomm::TeamCommConfig config;
  config.teamNumber = 19;
  config.playerNumber = 2;
  config.players = 5;
  teamcomm::TeammateTracker tracker(config);
  std::size_t pos = 0, fed = 0;
  rstime::Microseconds now = 1'000'000;
  while (pos < size) {
    const std::size_t n = std::min<std::size_t>(data[pos], size - pos - 1);
    ++pos;
    (void)tracker.onDatagram(in.subspan(pos, n), now);
    pos += n;
    ++fed;
    now += 70'000;
    tracker.age(now);
  }
  const auto& td = tracker.data();
  const std::uint64_t dropped = std::accumulate(td.dropped.begin(), td.dropped.end(), std::uint64_t{0});
  FUZZ_CHECK(td.accepted + dropped == fed);
  for (std::size_t i = 0; i < td.mates.size(); ++i)
    if (td.mates[i].accepted > 0) FUZZ_CHECK(i >= 1 && i <= config.players && i != config.playerNumber);
  return 0;
}
