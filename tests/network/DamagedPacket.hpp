// Damaged copies of a good packet, for the decoders' tests (GameController v7 and v18, team
// packets): each changes the one thing the expected rejection names.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace nettest {

// `packet` with byte `at` set to `value`.
inline std::vector<std::uint8_t> withByte(std::vector<std::uint8_t> packet, std::size_t at, std::uint8_t value) {
  packet.at(at) = value;
  return packet;
}

// `packet` one byte longer.
inline std::vector<std::uint8_t> withExtraByte(std::vector<std::uint8_t> packet) {
  packet.push_back(0);
  return packet;
}

}  // namespace nettest
