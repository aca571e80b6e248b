// libFuzzer target: the GameController v18 packet and "RGrt" v4 status packet parsers.
// Properties as fuzz_gc_v7; for the status packet, equal bytes after re-encoding except that
// the comparison is on the decoded value (floats: -0.0 and NaN payloads are not canonical).
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "FuzzCheck.hpp"
#include "gamecontroller/GameControlV18.hpp"
#include "gamecontroller/GameInterpreter.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::span<const std::uint8_t> in(data, size);
  if (auto d = gc::v18::decode(in)) {
    const std::vector<std::uint8_t> again = gc::v18::encode(*d);
    FUZZ_CHECK(again.size() == size && std::equal(again.begin(), again.end(), data));
    for (const auto& t : d->teams)
      for (std::uint8_t player = 0; player <= 21; ++player)
        FUZZ_CHECK(gc::interpret(*d, t.teamNumber, player).ok());
    FUZZ_CHECK(gc::parseGamePacket(18, in, d->teams[1].teamNumber, 20).ok());
    FUZZ_CHECK(gc::sniffVersion(in) == 18);
  }
  if (auto r = gc::v18::decodeReturn(in)) {
    const std::vector<std::uint8_t> again = gc::v18::encodeReturn(*r);
    FUZZ_CHECK(again.size() == size);
    auto back = gc::v18::decodeReturn(again);
    FUZZ_CHECK(back.ok() && *back == *r);  // finite floats: == is exact
  }
  return 0;
}
