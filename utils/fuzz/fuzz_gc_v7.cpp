// libFuzzer target: the GameController v7 packet and "RGrt" v1 return packet parsers.
// Properties: no crash or sanitizer report on any input; an accepted input re-encodes to the
// same bytes (the layout has no slack, so anything else is a decode bug); interpretation for
// either team never fails on an accepted packet.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "FuzzCheck.hpp"
#include "gamecontroller/GameControlV7.hpp"
#include "gamecontroller/GameInterpreter.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::span<const std::uint8_t> in(data, size);
  if (auto d = gc::v7::decode(in)) {
    const std::vector<std::uint8_t> again = gc::v7::encode(*d);
    FUZZ_CHECK(again.size() == size && std::equal(again.begin(), again.end(), data));
    for (const auto& t : d->teams)
      for (std::uint8_t player = 0; player <= 12; ++player)
        FUZZ_CHECK(gc::interpret(*d, t.teamNumber, player).ok());
    auto viaParse = gc::parseGamePacket(7, in, d->teams[0].teamNumber, 1);
    FUZZ_CHECK(viaParse.ok());
  }
  if (auto r = gc::v7::decodeReturn(in)) {
    const std::vector<std::uint8_t> again = gc::v7::encodeReturn(*r);
    FUZZ_CHECK(again.size() == size && std::equal(again.begin(), again.end(), data));
  }
  (void)gc::sniffVersion(in);
  return 0;
}
