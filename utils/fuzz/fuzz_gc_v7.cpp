// libFuzzer target: the GameController v7 packet and "RGrt" v1 return packet parsers.
// Properties: no crash or sanitizer report on any input; the game packet's as FuzzGamePacket.hpp;
// an accepted return packet re-encodes to the same bytes.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "FuzzCheck.hpp"
#include "FuzzGamePacket.hpp"
#include "gamecontroller/GameControlV7.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::span<const std::uint8_t> in(data, size);
  checkGamePacket(in, gc::v7::decode, gc::v7::encode, gc::v7::kMaxPlayers, static_cast<int>(gc::v7::kVersion));
  if (auto r = gc::v7::decodeReturn(in)) {
    const std::vector<std::uint8_t> again = gc::v7::encodeReturn(*r);
    FUZZ_CHECK(again.size() == size && std::equal(again.begin(), again.end(), data));
  }
  (void)gc::sniffVersion(in);
  return 0;
}
