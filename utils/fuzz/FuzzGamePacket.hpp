// The properties fuzz_gc_v7 and fuzz_gc_v18 check on an accepted GameController packet, for
// either version's decode/encode: it re-encodes to the same bytes (the layout has no slack, so
// anything else is a decode bug); interpretation for either team and every player number (0 and
// one past the last included) never fails; the version-dispatching parser and the version
// sniffer agree with the decoder.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "FuzzCheck.hpp"
#include "gamecontroller/GameInterpreter.hpp"

template <typename Decode, typename Encode>
void checkGamePacket(std::span<const std::uint8_t> in, Decode decode, Encode encode, std::size_t maxPlayers,
                     int version) {
  const auto d = decode(in);
  if (!d) return;
  const std::vector<std::uint8_t> again = encode(*d);
  FUZZ_CHECK(again.size() == in.size() && std::equal(again.begin(), again.end(), in.begin()));
  for (const auto& t : d->teams) {
    for (std::size_t player = 0; player <= maxPlayers + 1; ++player)
      FUZZ_CHECK(gc::interpret(*d, t.teamNumber, static_cast<std::uint8_t>(player)).ok());
    FUZZ_CHECK(gc::parseGamePacket(version, in, t.teamNumber, 1).ok());
  }
  FUZZ_CHECK(gc::sniffVersion(in) == version);
}
