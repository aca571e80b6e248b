// libFuzzer target: the GameController v18 packet and "RGrt" v4 status packet parsers.
// Properties: no crash or sanitizer report on any input; the game packet's as FuzzGamePacket.hpp;
// for the status packet, equal bytes after re-encoding except that the comparison is on the
// decoded value (floats: -0.0 and NaN payloads are not canonical).
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "FuzzCheck.hpp"
#include "FuzzGamePacket.hpp"
#include "gamecontroller/GameControlV18.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::span<const std::uint8_t> in(data, size);
  checkGamePacket(in, gc::v18::decode, gc::v18::encode, gc::v18::kMaxPlayers, gc::v18::kVersion);
  if (auto r = gc::v18::decodeReturn(in)) {
    const std::vector<std::uint8_t> again = gc::v18::encodeReturn(*r);
    FUZZ_CHECK(again.size() == size);
    auto back = gc::v18::decodeReturn(again);
    FUZZ_CHECK(back.ok() && *back == *r);  // finite floats: == is exact
  }
  return 0;
}
